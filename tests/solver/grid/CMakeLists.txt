sailtank_add_test(test_structured_grid SOURCES test_structured_grid.cpp LIBS sailtank_solver LABELS solver)
sailtank_add_test(test_oo_grid SOURCES test_oo_grid.cpp LIBS sailtank_solver LABELS grid)
