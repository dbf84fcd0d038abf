# tests of solver/flow
sailtank_add_test(test_flow_operators SOURCES test_flow_operators.cpp LIBS sailtank_solver LABELS flow)
sailtank_add_test(test_flow_cases SOURCES test_flow_cases.cpp LIBS sailtank_solver LABELS flow)
sailtank_add_test(test_flow_robustness SOURCES test_flow_robustness.cpp LIBS sailtank_solver LABELS flow)
add_subdirectory(turbulence)
