# tests of solver/geometry
sailtank_add_test(test_hull_surface SOURCES test_hull_surface.cpp LIBS sailtank_solver LABELS solver)
sailtank_add_test(test_waterline_search SOURCES test_waterline_search.cpp LIBS sailtank_solver LABELS solver)
sailtank_add_test(test_hydrostatics SOURCES test_hydrostatics.cpp LIBS sailtank_solver LABELS solver)
sailtank_add_test(test_hull_file SOURCES test_hull_file.cpp LIBS sailtank_solver LABELS solver)
sailtank_add_test(test_shipped_hulls SOURCES test_shipped_hulls.cpp LIBS sailtank_solver LABELS solver)
