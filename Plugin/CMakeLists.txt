# The ParaView plugin: the project's modules (built by the top level against ParaView's VTK),
# client-server wrapped, with the filters' and the representation's server-manager proxies.
paraview_add_plugin(CurviFlow
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES CurviFlow::Filters CurviFlow::Rendering CurviFlow::ParaViewRepresentation
  SERVER_MANAGER_XML CurviFlowFilters.xml CurviFlowRepresentation.xml)
