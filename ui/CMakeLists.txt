# Qt6 desktop application. VTK is embedded through a QOpenGLWidget (see docs/rendering.md).
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)
set(CMAKE_AUTOMOC ON)

add_library(sailtank_ui STATIC MainWindow.cpp MainWindow.hpp)
target_include_directories(sailtank_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sailtank_ui PUBLIC sailtank_app Qt6::Widgets Qt6::OpenGLWidgets)

add_executable(sailtank gui_main.cpp)
target_link_libraries(sailtank PRIVATE sailtank_ui)
set_target_properties(sailtank PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
