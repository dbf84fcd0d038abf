sailtank_add_test(test_core SOURCES test_gauss_legendre.cpp LIBS sailtank_solver LABELS solver)
