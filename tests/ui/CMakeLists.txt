# tests of ui/. The scene and renderer tests run with no display (each clears DISPLAY itself).
sailtank_add_test(test_ui_scene
  SOURCES test_tank_scene.cpp test_result_directory.cpp test_session_scene.cpp ImageRegression.cpp
  LIBS sailtank_headless
  LABELS ui)
