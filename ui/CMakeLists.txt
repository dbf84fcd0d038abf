# Desktop application and renderer (docs/rendering.md explains the pieces).
#   sailtank_scene     VTK scene of the tank from plain data; no Qt, no window.
#   sailtank_headless  OSMesa rendering + glX* interposition + the `render` command; an OBJECT
#                      library so that its glX* definitions land in the executable itself.
#   sailtank_ui        Qt6 widgets (VTK embedded through QOpenGLWidget); GLX, never OSMesa.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral FiltersGeometry
  FiltersSources IOImage IOXML ImagingCore InteractionStyle RenderingAnnotation RenderingCore
  RenderingFreeType RenderingOpenGL2)
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)
find_library(SAILTANK_OSMESA_LIBRARY NAMES OSMesa REQUIRED)

# --- scene -------------------------------------------------------------------------------------
# The colour maps are ParaView-format JSON in resources/colormaps; embed them in the library.
set(_colourmaps ${PROJECT_SOURCE_DIR}/resources/colormaps)
file(READ ${_colourmaps}/cool_warm.json SAILTANK_COLOURMAP_COOL_WARM)
file(READ ${_colourmaps}/viridis.json SAILTANK_COLOURMAP_VIRIDIS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${_colourmaps}/cool_warm.json ${_colourmaps}/viridis.json)
configure_file(scene/ColourMapSources.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/ColourMapSources.hpp @ONLY)

add_library(sailtank_scene STATIC
  scene/ColourMaps.cpp scene/ImageFiles.cpp scene/SessionScene.cpp scene/TankScene.cpp)
target_include_directories(sailtank_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sailtank_scene PUBLIC sailtank_app ${VTK_LIBRARIES}
  PRIVATE nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS sailtank_scene MODULES ${VTK_LIBRARIES})

# --- headless renderer -------------------------------------------------------------------------
add_library(sailtank_headless OBJECT
  headless/GlxInterposition.cpp headless/OffscreenRender.cpp headless/OsmesaContext.cpp
  headless/RenderCommand.cpp)
target_link_libraries(sailtank_headless PUBLIC sailtank_scene)
vtk_module_autoinit(TARGETS sailtank_headless MODULES ${VTK_LIBRARIES})
# Whatever links this: libOSMesa becomes the first DT_NEEDED, so GL entry points resolve to it
# rather than to glvnd's libOpenGL, and the glX* definitions are exported so that libGLEW binds
# to them. These options precede the objects and libraries on the link line.
target_link_options(sailtank_headless INTERFACE
  "LINKER:--no-as-needed" "${SAILTANK_OSMESA_LIBRARY}" "LINKER:--export-dynamic-symbol=glX*")

add_executable(sailtank-render headless/render_main.cpp)
target_link_libraries(sailtank-render PRIVATE sailtank_headless)
set_target_properties(sailtank-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# --- Qt application ----------------------------------------------------------------------------
# The run controller has no Qt (a candidate for app/): its own library.
add_library(sailtank_run STATIC run/RunController.cpp run/RunReportQueue.cpp)
target_include_directories(sailtank_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sailtank_run PUBLIC Threads::Threads Eigen3::Eigen)

set(CMAKE_AUTOMOC ON)
add_library(sailtank_ui STATIC
  MainWindow.cpp MainWindow.hpp
  widgets/SessionForm.cpp widgets/SessionForm.hpp
  widgets/TankView.cpp widgets/TankView.hpp
  widgets/TimeHistoryPlot.cpp widgets/TimeHistoryPlot.hpp
  run/YachtSimulation.cpp run/YachtSimulation.hpp)
target_include_directories(sailtank_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sailtank_ui PUBLIC sailtank_app sailtank_scene sailtank_run Qt6::Widgets
  Qt6::OpenGLWidgets)
vtk_module_autoinit(TARGETS sailtank_ui MODULES ${VTK_LIBRARIES})

add_executable(sailtank gui_main.cpp)
target_link_libraries(sailtank PRIVATE sailtank_ui)
set_target_properties(sailtank PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
