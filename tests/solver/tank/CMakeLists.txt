sailtank_add_test(test_michell SOURCES test_michell.cpp LIBS sailtank_solver LABELS tank)
sailtank_add_test(test_free_surface SOURCES test_free_surface.cpp LIBS sailtank_solver LABELS tank)
sailtank_add_test(test_hull_loads SOURCES test_hull_loads.cpp LIBS sailtank_solver LABELS tank)
sailtank_add_test(test_wave_basin SOURCES test_wave_basin.cpp LIBS sailtank_solver LABELS tank)
