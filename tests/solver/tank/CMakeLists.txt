sailtank_add_test(test_michell SOURCES test_michell.cpp LIBS sailtank_solver LABELS tank)
