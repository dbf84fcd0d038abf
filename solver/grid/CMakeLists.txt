target_sources(sailtank_solver PRIVATE StructuredGrid.cpp OOGrid.cpp)
