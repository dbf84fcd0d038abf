#include "app/SessionTank.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "app/SessionError.hpp"
#include "app/SessionGrid.hpp"
#include "app/SessionHull.hpp"
#include "app/SessionYacht.hpp"

namespace sailtank {

namespace {

turbulence::TurbulenceModel tankTurbulenceModel(TurbulenceModel m) {
    switch (m) {
        case TurbulenceModel::Laminar: return turbulence::TurbulenceModel::Laminar;
        case TurbulenceModel::BaldwinLomax: return turbulence::TurbulenceModel::BaldwinLomax;
        case TurbulenceModel::Smagorinsky: return turbulence::TurbulenceModel::Smagorinsky;
        case TurbulenceModel::Hybrid: break;
    }
    return turbulence::TurbulenceModel::Hybrid;
}

}  // namespace

TankModel sessionFlowModel(const Session& s, const std::filesystem::path& file) {
    const std::string f = file.string();
    TankModel m;
    m.hull = sessionHullSurface(s, file);
    m.scales = sessionScales(s);
    if (!(m.scales.speed_mps > 0.0))
        throw SessionError(f, "/procedure/speed", "a speed above 0 for the CFD tank (its reference speed U)");
    // The simulation's Reynolds number (paper: 1e5-1e6) through the viscosity; the real water's
    // viscosity stays in sessionFrictionScaling for the full-size friction (Eq. 16).
    m.scales.constants.kinematic_viscosity = m.scales.speed_mps * m.scales.length_m / s.numerics.reynolds_number;
    const GridDimensions grid = sessionGridDimensions(s.numerics);
    if (grid.ni < 8 || grid.nj < 4 || grid.nk < 4)
        throw SessionError(f, "/numerics/grid", "at least 8 x 4 x 4 cells for the O-O grid");
    m.grid.ni = grid.ni;
    m.grid.nj = grid.nj;
    m.grid.nk = grid.nk;
    m.grid.firstCellHeight = firstCellHeightForYPlus(1.0, s.numerics.reynolds_number);
    if (s.numerics.time_step.kind == TimeStepSpec::Kind::Cfl)
        m.scheme.courantNumber = s.numerics.time_step.value;
    m.turbulence.model = tankTurbulenceModel(s.numerics.turbulence_model);
    const bool implicitPoles = s.numerics.pole_layers == PoleLayers::Implicit;
    m.implicitPoleLayers = implicitPoles ? 1 : 0;
    m.freeSurface.localStepPoleColumns = implicitPoles ? 2 : 0;  // the nodes of the pole layer's cells
    return m;
}

TankModel sessionTankModel(const Session& s, const std::filesystem::path& file) {
    const std::string f = file.string();
    if (s.procedure.type != ProcedureType::Towing)
        throw SessionError(f, "/procedure/type",
                           "\"towing\" for the CFD towing tank (--hull-forces cfd runs a hull towed at a "
                           "fixed attitude; the other procedures run the coupled boat with CfdHullForces)");
    for (int d = 0; d < kDofCount; ++d)
        if (s.procedure.dofs[d].mode != DofBinding::Fixed)
            throw SessionError(f, "/procedure/dofs", "every DOF fixed for the CFD towing tank");
    TankModel m = sessionFlowModel(s, file);
    m.attitude = toAttitude(s.hull.attitude);
    m.centreOfGravity = s.mass.cg_m;
    m.startupTime = s.procedure.speed_ramp_time_s / m.scales.timeScale_s();
    m.freeSurface.enabled = s.numerics.water_surface == WaterSurface::Free;
    return m;
}

std::shared_ptr<CfdHullForces> sessionCfdHullForces(const Session& s, const std::filesystem::path& file,
                                                    const RigidBodyState& initial) {
    if (s.numerics.water_surface != WaterSurface::Free)
        throw SessionError(file.string(), "/numerics/water_surface",
                           "\"free\" for the coupled boat (the double body's fixed water plane carries no "
                           "hydrostatics; it is for the towing tank)");
    return std::make_shared<CfdHullForces>(sessionFlowModel(s, file), sessionMass(s), initial);
}

TowingRunCriterion sessionTowingCriterion(const Session& s, const TankModel& m) {
    TowingRunCriterion c;
    c.maxSteps = s.numerics.max_steps;
    c.ctTolerance = s.numerics.steady_state.force_tolerance;
    // All three windows after the start-up when they are given in time.
    c.minimumTime = m.startupTime + 1.0;
    if (s.numerics.steady_state.window_s) {
        c.window = *s.numerics.steady_state.window_s / m.scales.timeScale_s();
        c.minimumTime = m.startupTime + 3.0 * c.window;
    } else {
        c.windowSteps = s.numerics.steady_state.window_steps;
    }
    if (s.numerics.time_step.kind == TimeStepSpec::Kind::Fixed) c.timeStep = s.numerics.time_step.value / m.scales.timeScale_s();
    if (s.procedure.duration_s) c.maxTime = *s.procedure.duration_s / m.scales.timeScale_s();
    return c;
}

FrictionScaling sessionFrictionScaling(const Session& s) {
    const ReferenceScales real = sessionScales(s);
    FrictionScaling f;
    f.reynoldsSimulation = s.numerics.reynolds_number;
    f.reynoldsFullScale = real.reynoldsNumber();
    return f;
}

}  // namespace sailtank
