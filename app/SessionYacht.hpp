#pragma once
// The session as the coupled boat of solver/motion: mass, appendages, sails, wind, autopilot and
// procedure mapped to a YachtModel, the initial YachtState and the time step, and the fast hull
// model (not CFD) of the session's hull. Every mapping error is a SessionError naming the session
// file, the JSON pointer of the field and what was expected.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/Session.hpp"
#include "solver/core/Scales.hpp"
#include "solver/geometry/HullSurface.hpp"
#include "solver/motion/SailingYacht.hpp"

namespace sailtank {

// L the session's reference length, U its procedure speed (target or initial).
ReferenceScales sessionScales(const Session& session);

MassProperties sessionMass(const Session& session);
Appendages sessionAppendages(const Session& session, const std::filesystem::path& file);
// Sails absent: an empty plan (no sail forces).
SailPlan sessionSailPlan(const Session& session, const std::filesystem::path& file);
// The true wind for the boat at its initial heading; wind absent: calm.
Wind sessionWind(const Session& session);
// Paper Eq. 23: the session's Gp', Gd' are per non-dimensional time t U / L.
AutopilotGains sessionAutopilotGains(const Session& session);
RudderLimits sessionRudderLimits(const Session& session);
// The phases of the session's procedure (per-DOF bindings, damping, forced histories, speed and
// attitude ramps, autopilot engagement).
Procedure sessionProcedure(const Session& session, const std::filesystem::path& file);
// The time step in seconds: time_step_s as given, or the Courant number times the lengthwise
// cell size L / ni over U.
double sessionTimeStep(const Session& session);
// The heading [rad] the session's autopilot target is relative to: the initial heading.
double sessionReferenceHeading(const Session& session);
// The step a run of the session ends at with time step dt: the procedure's duration_s if given,
// else numerics.max_steps.
long sessionLastStep(const Session& session, double dt);

YachtModel sessionYachtModel(const Session& session, const std::filesystem::path& file);
// The state at t = 0: the hull at its session attitude (upright and straight ahead when the
// leeway-heel test ramps them in), moving at the procedure speed unless it is ramped from rest.
YachtState initialYachtState(const Session& session);

// Canoe-body particulars of the DSYHS regression from the hull surface floating upright and free
// at the session's mass and centre of gravity. SessionError (/hull) where the hull is out of the
// water or its proportions are outside the regression's range; a form parameter (Cp, LCB, LCF)
// outside it is taken at the range's edge with a message in `warnings`.
CanoeBody sessionCanoeBody(const Session& session, const HullSurface& hull,
                           const std::filesystem::path& file, std::vector<std::string>& warnings);
// The fast model (not CFD): DSYHS + ITTC-57 + buoyancy of the hull surface (coarse integration,
// it is evaluated several times per step).
std::shared_ptr<FastHullModel> sessionFastHullModel(const Session& session,
                                                    const std::filesystem::path& file,
                                                    std::vector<std::string>& warnings);

}  // namespace sailtank
