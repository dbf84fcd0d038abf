target_sources(sailtank_solver PRIVATE Attitude.cpp GaussLegendre.cpp)
