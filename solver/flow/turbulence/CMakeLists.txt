# sources of solver/flow/turbulence
target_sources(sailtank_solver PRIVATE
  WallLaw.cpp
  BaldwinLomax.cpp
  Smagorinsky.cpp
  HybridBlending.cpp
  EddyViscosity.cpp)
