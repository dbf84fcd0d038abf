# sources of solver/motion: 6-DOF rigid body, appendages, sails, autopilot, hull forces, coupling
target_sources(sailtank_solver PRIVATE
  Autopilot.cpp
  HullForces.cpp
  LiftingSurface.cpp
  MotionHistory.cpp
  Procedure.cpp
  RigidBody.cpp
  SailPlan.cpp
  SailingYacht.cpp)
