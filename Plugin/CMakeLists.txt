# The ParaView plugin: the project's modules (built by the top level against ParaView's VTK),
# client-server wrapped, with the filters', the reader's and the representation's
# server-manager proxies; in the GUI (ParaView built with Qt), the auto-start components that
# keep the representation's animation rendering while it is shown and frame the body at its
# first use.
set(sources)
set(interfaces)
if (PARAVIEW_USE_QT)
  find_package(Qt5 REQUIRED COMPONENTS Core)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqCurviFlowAnimationManager
    STARTUP onStartup
    SHUTDOWN onShutdown
    INTERFACES autostart_interface
    SOURCES autostart_sources)
  list(APPEND interfaces ${autostart_interface})
  list(APPEND sources ${autostart_sources}
    pqCurviFlowAnimationManager.cxx pqCurviFlowAnimationManager.h)
  # ... and the one that moves the camera to the body at the first switch to the representation.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqCurviFlowFirstView
    STARTUP onStartup
    SHUTDOWN onShutdown
    INTERFACES first_view_interface
    SOURCES first_view_sources)
  list(APPEND interfaces ${first_view_interface})
  list(APPEND sources ${first_view_sources} pqCurviFlowFirstView.cxx pqCurviFlowFirstView.h
    pqCurviFlowRepresentationName.h)
endif ()

paraview_add_plugin(CurviFlow
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  UI_INTERFACES ${interfaces}
  SOURCES ${sources}
  MODULES CurviFlow::Filters CurviFlow::IO CurviFlow::Rendering CurviFlow::ParaViewRepresentation
  SERVER_MANAGER_XML CurviFlowFilters.xml CurviFlowReader.xml CurviFlowRepresentation.xml)

if (PARAVIEW_USE_QT)
  target_link_libraries(CurviFlow PRIVATE ParaView::pqCore ParaView::RemotingViews)
endif ()
