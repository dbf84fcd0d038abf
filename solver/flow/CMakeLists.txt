# sources of solver/flow
find_package(MPI REQUIRED COMPONENTS C CXX)
target_sources(sailtank_solver PRIVATE
  FiniteVolumeMetrics.cpp
  FlowBoundary.cpp
  FlowModel.cpp
  FlowOperators.cpp
  FlowSolver.cpp
  PressureEquation.cpp
  PressureSolver.cpp)
target_include_directories(sailtank_solver PRIVATE /usr/include/hypre)
target_link_libraries(sailtank_solver PUBLIC MPI::MPI_CXX HYPRE)
add_subdirectory(turbulence)
