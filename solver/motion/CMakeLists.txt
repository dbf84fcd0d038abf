# sources of solver/motion: 6-DOF rigid body, appendages, sails, autopilot, hull forces, coupling
target_sources(sailtank_solver PRIVATE
  RigidBody.cpp)
