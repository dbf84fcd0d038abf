# tests of ui/. The scene and renderer tests run with no display (each clears DISPLAY itself).
sailtank_add_test(test_ui_scene
  SOURCES test_tank_scene.cpp test_result_directory.cpp test_session_scene.cpp
    test_glx_interposition.cpp ImageRegression.cpp
  LIBS sailtank_headless
  LABELS ui)

sailtank_add_test(test_ui_run
  SOURCES test_run_controller.cpp
  LIBS sailtank_run
  LABELS ui)

# The main window under Xvfb (QTest, not gtest: test discovery would need a display).
add_executable(test_ui_main_window test_main_window.cpp)
set_target_properties(test_ui_main_window PROPERTIES AUTOMOC ON)
find_package(Qt6 REQUIRED COMPONENTS Test)
target_link_libraries(test_ui_main_window PRIVATE sailtank_ui Qt6::Test)
add_test(NAME ui.MainWindow
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_under_xvfb.sh $<TARGET_FILE:test_ui_main_window>)
set_tests_properties(ui.MainWindow PROPERTIES LABELS ui TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# Runs in the main window: built on the worker, continued from a saved restart state, as the CLI.
add_executable(test_ui_window_runs test_window_runs.cpp)
set_target_properties(test_ui_window_runs PROPERTIES AUTOMOC ON)
target_link_libraries(test_ui_window_runs PRIVATE sailtank_ui Qt6::Test)
target_compile_definitions(test_ui_window_runs PRIVATE SAILTANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAILTANK_CLI="$<TARGET_FILE:sailtank-cli>")
add_dependencies(test_ui_window_runs sailtank-cli)
add_test(NAME ui.WindowRuns
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_under_xvfb.sh $<TARGET_FILE:test_ui_window_runs>)
set_tests_properties(ui.WindowRuns PROPERTIES LABELS ui TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")

sailtank_add_test(test_ui_yacht_simulation
  SOURCES test_yacht_simulation.cpp
  LIBS sailtank_ui
  LABELS ui)

# sailtank-cli run --screenshot-every with the fast hull model: the real binaries.
sailtank_add_test(test_ui_cli_frames
  SOURCES test_cli_frames.cpp
  LIBS sailtank_app
  LABELS ui)
target_compile_definitions(test_ui_cli_frames PRIVATE SAILTANK_CLI="$<TARGET_FILE:sailtank-cli>")
add_dependencies(test_ui_cli_frames sailtank-cli sailtank-render)
target_compile_definitions(test_ui_main_window PRIVATE SAILTANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAILTANK_CLI="$<TARGET_FILE:sailtank-cli>")
add_dependencies(test_ui_main_window sailtank-cli)
