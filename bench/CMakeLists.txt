# Benchmarks and long validation programs: run by hand (scripts/bench.sh), never as tests.
add_executable(bench_flow_step bench_flow_step.cpp)
target_link_libraries(bench_flow_step PRIVATE sailtank_solver)
add_executable(bench_flow_turbulent_plate bench_flow_turbulent_plate.cpp)
target_link_libraries(bench_flow_turbulent_plate PRIVATE sailtank_solver)
add_executable(bench_grid_regeneration bench_grid_regeneration.cpp)
target_link_libraries(bench_grid_regeneration PRIVATE sailtank_solver)

find_package(benchmark REQUIRED)
add_executable(bench_motion_step bench_motion_step.cpp)
target_link_libraries(bench_motion_step PRIVATE sailtank_solver benchmark::benchmark)
