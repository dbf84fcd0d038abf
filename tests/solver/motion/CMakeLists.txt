# tests of solver/motion
sailtank_add_test(test_motion_rigid_body SOURCES test_rigid_body.cpp LIBS sailtank_solver LABELS solver motion)
sailtank_add_test(test_motion_appendages SOURCES test_appendages.cpp LIBS sailtank_solver LABELS solver motion)
sailtank_add_test(test_motion_sails SOURCES test_sails.cpp LIBS sailtank_solver LABELS solver motion)
sailtank_add_test(test_motion_autopilot SOURCES test_autopilot.cpp LIBS sailtank_solver LABELS solver motion)
sailtank_add_test(test_motion_hull_forces SOURCES test_hull_forces.cpp LIBS sailtank_solver LABELS solver motion)
sailtank_add_test(test_motion_sailing_yacht SOURCES test_sailing_yacht.cpp LIBS sailtank_solver LABELS solver motion)
sailtank_add_test(test_motion_coupling_added_mass SOURCES test_coupling_added_mass.cpp LIBS sailtank_solver LABELS solver motion)
