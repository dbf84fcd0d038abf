target_sources(sailtank_solver PRIVATE MichellWaveResistance.cpp FreeSurface.cpp HullLoads.cpp
  FreeSurfaceCoupling.cpp TowingTank.cpp
  TowingRun.cpp TankStateFile.cpp CfdHullForces.cpp)
