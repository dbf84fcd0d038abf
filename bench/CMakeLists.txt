# benchmarks
add_executable(bench_flow_step bench_flow_step.cpp)
target_link_libraries(bench_flow_step PRIVATE sailtank_solver)
