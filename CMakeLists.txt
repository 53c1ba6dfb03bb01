cmake_minimum_required(VERSION 3.16)
project(CurviFlow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Installed programs find the installed libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

option(BUILD_TESTING "Build CurviFlow's tests" ON)
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(CURVIFLOW_WRAP_PYTHON "Build the Python package 'curviflow'" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for every target (.ci/run builds a second tree
# with it; Python wrapping off there: Debian's python3 is not built with ASan).
option(CURVIFLOW_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if (CURVIFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif ()
# Real CFD data sets used by the tests that read real data (never copied here).
set(CURVIFLOW_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder holding bluntfin/, combustor/, lox_post/, bluntfin_multiblock/")

set(CURVIFLOW_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore FiltersFlowPaths FiltersGeneral FiltersGeometry FiltersSources IOImage IOParallel IOXML IOLegacy
  RenderingCore RenderingVolume RenderingVolumeOpenGL2 RenderingOpenGL2 TestingCore TestingRendering
  InteractionStyle RenderingFreeType IOCGNSReader cgns IOParallelXML FiltersExtraction ParallelCore)
# ParaView's CMake package, where it is installed (Debian's paraview-dev), brings ParaView's own
# VTK (9.2 for ParaView 5.11), which the modules then build on, and the plugin (Plugin/).
# Without it, a standalone VTK >= 9.1 (Debian's libvtk9-dev) and no plugin.
find_package(ParaView QUIET)
find_package(VTK 9.1 REQUIRED COMPONENTS ${CURVIFLOW_VTK_COMPONENTS}
  OPTIONAL_COMPONENTS WrappingPythonCore Python ParallelMPI)
find_package(glm REQUIRED)
if (TARGET glm::glm)
  set(CURVIFLOW_GLM_TARGET glm::glm)
else ()
  set(CURVIFLOW_GLM_TARGET glm)
endif ()

include(CTest)
if (BUILD_TESTING)
  # Baselines are plain PNG files in the tree; ExternalData needs a local store.
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects"
    CACHE STRING "Local object store for ExternalData")
  set(VTK_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
  file(MAKE_DIRECTORY "${VTK_TEST_OUTPUT_DIR}")
endif ()

# Header-only helpers shared by tests, benchmarks and examples (data location, PLOT3D reading).
include_directories("${CMAKE_CURRENT_SOURCE_DIR}/Utilities")

vtk_module_find_modules(curviflow_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
set(curviflow_requested CurviFlow::Kernels CurviFlow::Filters CurviFlow::IO CurviFlow::Rendering)
if (ParaView_FOUND)
  # The ParaView representation (Plugin/Representation) builds on ParaView's RemotingViews.
  list(APPEND curviflow_requested CurviFlow::ParaViewRepresentation)
endif ()
vtk_module_scan(
  MODULE_FILES ${curviflow_module_files}
  REQUEST_MODULES ${curviflow_requested}
  PROVIDES_MODULES curviflow_modules
  ENABLE_TESTS "${BUILD_TESTING}")

vtk_module_build(
  MODULES ${curviflow_modules}
  INSTALL_EXPORT CurviFlow
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/curviflow"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/curviflow"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0"
  TEST_DIRECTORY_NAME "Testing"
  TEST_INPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/ExternalData/Testing")

set(CURVIFLOW_PYTHON_PACKAGE_DIR "")
if (CURVIFLOW_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  # Debian's layout, whichever VTK (ParaView's suggests lib/python3.11/site-packages).
  set(curviflow_python_destination "lib/python3/dist-packages")
  set(curviflow_python_modules ${curviflow_modules})
  list(REMOVE_ITEM curviflow_python_modules CurviFlow::ParaViewRepresentation)
  vtk_module_wrap_python(
    MODULES ${curviflow_python_modules}
    TARGET CurviFlow::Python
    PYTHON_PACKAGE curviflow
    MODULE_DESTINATION "${curviflow_python_destination}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF
    INSTALL_EXPORT CurviFlowPython)
  set(CURVIFLOW_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/${curviflow_python_destination}")
  configure_file(Python/curviflow/__init__.py
    "${CURVIFLOW_PYTHON_PACKAGE_DIR}/curviflow/__init__.py" COPYONLY)
  install(FILES Python/curviflow/__init__.py
    DESTINATION "${curviflow_python_destination}/curviflow")
endif ()

# find_package(curviflow): the package configuration next to the exported targets.
include(CMakePackageConfigHelpers)
string(REPLACE ";" " " CURVIFLOW_VTK_COMPONENTS "${CURVIFLOW_VTK_COMPONENTS}")
set(CURVIFLOW_WITH_PARAVIEW OFF)
if (ParaView_FOUND)
  set(CURVIFLOW_WITH_PARAVIEW ON)
endif ()
configure_package_config_file(CMake/curviflow-config.cmake.in
  "${CMAKE_BINARY_DIR}/curviflow-config.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/curviflow")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/curviflow-config-version.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/curviflow-config.cmake"
  "${CMAKE_BINARY_DIR}/curviflow-config-version.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/curviflow")

# The ParaView plugin, when the project is built on ParaView's VTK (see find_package(ParaView)
# above): the same modules, wrapped for ParaView's client-server layer, with the filters'
# proxies (Plugin/).
option(CURVIFLOW_PARAVIEW_PLUGIN "Build the ParaView plugin (needs ParaView's CMake package)"
  "${ParaView_FOUND}")
if (CURVIFLOW_PARAVIEW_PLUGIN)
  if (NOT ParaView_FOUND)
    message(FATAL_ERROR "CURVIFLOW_PARAVIEW_PLUGIN needs ParaView (paraview-dev, python3-paraview).")
  endif ()
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS curviflow_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${curviflow_plugins}
    TARGET CurviFlowParaViewPlugins
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "curviflow/plugins"
    ADD_INSTALL_RPATHS ON)
  set(CURVIFLOW_PARAVIEW_PLUGIN_FILE
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/curviflow/plugins/CurviFlow/CurviFlow.so")
  if (BUILD_TESTING)
    add_subdirectory(Plugin/Testing)
  endif ()
endif ()

add_subdirectory(Examples)
add_subdirectory(Benchmarks)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
