#pragma once
// The CFD towing tank a session describes (issue 5): the hull towed at the session's attitude and
// speed, the simulation at the session's Reynolds number (the viscosity set to U L / Re), the O-O
// grid and time step of its numerics, and the steady-state criterion of the run.
#include <filesystem>
#include <memory>

#include "app/Session.hpp"
#include "solver/tank/CfdHullForces.hpp"
#include "solver/tank/TowingRun.hpp"

namespace sailtank {

// The tank's hull, scales, O-O grid and numerics of any session: U its procedure speed, the
// simulation at its Reynolds number (the viscosity set to U L / Re). SessionError for a zero speed
// or too small a grid.
TankModel sessionFlowModel(const Session& session, const std::filesystem::path& sessionFile);

// Throws SessionError (file, JSON pointer, expectation) for what the tank cannot run: a
// procedure other than towing, a DOF that is not fixed, a zero speed, too small a grid.
TankModel sessionTankModel(const Session& session, const std::filesystem::path& sessionFile);

// Steady when Ct changes by less than numerics/steady_state/force_tolerance over window_steps
// steps, after the speed ramp and one L / U; at most numerics/max_steps steps.
TowingRunCriterion sessionTowingCriterion(const Session& session, const TankModel& model);

// The CFD hull forces of the coupled boat (a procedure other than towing): the session's flow
// model driven by the rigid body from `initial`.
std::shared_ptr<CfdHullForces> sessionCfdHullForces(const Session& session, const std::filesystem::path& sessionFile,
                                                    const RigidBodyState& initial);

// The ITTC-1957 friction coefficients at the simulation's and the full-size (real water)
// Reynolds numbers, for Eq. 16.
FrictionScaling sessionFrictionScaling(const Session& session);

}  // namespace sailtank
