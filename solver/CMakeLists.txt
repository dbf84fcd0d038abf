# Pure C++ numerical core: Eigen, the pressure solver library, threads. No Qt, no VTK.
add_library(sailtank_solver STATIC)
target_include_directories(sailtank_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sailtank_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX Threads::Threads)

# Each part lists its own sources with target_sources(sailtank_solver PRIVATE ...).
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(grid)
add_subdirectory(flow)
add_subdirectory(motion)
add_subdirectory(tank)
