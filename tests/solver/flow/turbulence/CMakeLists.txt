# tests of solver/flow/turbulence
sailtank_add_test(test_smagorinsky SOURCES test_smagorinsky.cpp LIBS sailtank_solver LABELS flow)
sailtank_add_test(test_baldwin_lomax SOURCES test_baldwin_lomax.cpp LIBS sailtank_solver LABELS flow)
sailtank_add_test(test_hybrid_blending SOURCES test_hybrid_blending.cpp LIBS sailtank_solver LABELS flow)
sailtank_add_test(test_flat_plate_boundary_layer SOURCES test_flat_plate_boundary_layer.cpp LIBS sailtank_solver LABELS flow)
