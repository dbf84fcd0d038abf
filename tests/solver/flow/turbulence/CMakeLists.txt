# tests of solver/flow/turbulence
sailtank_add_test(test_smagorinsky SOURCES test_smagorinsky.cpp LIBS sailtank_solver LABELS flow)
