# sources of solver/geometry
target_sources(sailtank_solver PRIVATE HullSurface.cpp WaterlineSearch.cpp Hydrostatics.cpp HullFile.cpp)
