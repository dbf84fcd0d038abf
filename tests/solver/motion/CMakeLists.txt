# tests of solver/motion
sailtank_add_test(test_motion_rigid_body SOURCES test_rigid_body.cpp LIBS sailtank_solver LABELS solver motion)
