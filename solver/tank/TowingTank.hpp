#pragma once
// The free-surface towing tank: the hull towed along +x through water at rest at a fixed or
// prescribed attitude (relative to the towing carriage), the O-O grid travelling with it and regenerated every step from the hull, its attitude and the free surface,
// the flow solver stepped from the old grid to the new one, the free surface moved by its
// kinematic condition and the hull loads integrated. One time step follows the block diagram of
// the paper (Fig. 2):
//   regenerateGrid()    O-O grid for the attitude at t + dt and the free surface h^n (Eqs. 22-23)
//   flowStep()          Eqs. 1-3 from the old to the new grid (swept volumes, GCL), with
//                       P = h / Fn^2 and du/dn = 0 on the free-surface faces (Eq. 10), the
//                       no-slip moving hull (Eqs. 4, 5, 8), still water entering through the
//                       upstream half of the outer hemisphere and an outlet on the downstream
//                       half whose net flux keeps the basin's volume (levelRelaxationRate)
//   updateFreeSurface() Eq. 9 from the surface velocity and the node velocity, with a damping
//                       zone next to the outer boundary
//   computeForces()     Eqs. 14-15 from the hull faces' P and wall shear
// (before flowStep the eddy viscosity of the turbulence model, Eq. 11, from the current flow)
//   [motion]            a fixed or prescribed attitude (step()), or the attitude and motion at
//                       t + dt that a rigid body gives (stepTo(), CfdHullForces).
// Non-dimensional inside (L, U: x / L, u / U, t U / L); SI at the boundary through Scales.hpp.
#include <array>
#include <functional>
#include <memory>
#include <string>

#include "solver/core/Attitude.hpp"
#include "solver/core/Scales.hpp"
#include "solver/flow/FlowState.hpp"
#include "solver/flow/turbulence/EddyViscosity.hpp"
#include "solver/geometry/HullSurface.hpp"
#include "solver/grid/OOGrid.hpp"
#include "solver/tank/FreeSurface.hpp"
#include "solver/tank/HullLoads.hpp"

namespace sailtank {

class FlowSolver;

struct TankFreeSurfaceOptions {
    // false: the double-body flow, the plane z = 0 a symmetry plane (slip wall) instead of a
    // free surface; its pressure drag is the viscous pressure drag (a form factor's share).
    bool enabled = true;
    // Damping zone between dampingStart * R and R on the free surface, R the outer radius, with
    // relaxation rate `dampingStrength` (in U / L) at the rim (WaveDampingZone).
    double dampingStart = 0.6;
    double dampingStrength = 2.0;
    // The hull's wall layer on the sheets (wallLayerRows), / L: h there is taken from the first
    // row outside it instead of Eq. 9.
    double wallLayer = 0.002;
    // The sheets' first and last node columns, on and next to the pole lines ahead of the stem
    // and behind the stern (i = 0, 1 and ni - 1, ni), advance at their own step, limited to the
    // scheme's Courant number (advanceFreeSurface's local columns), and are left out of the time
    // step. They are the nodes of the implicit pole layers' cells (TankModel::implicitPoleLayers
    // + 1 columns), whose girthwise width vanishes at the pole line: with the pole layers
    // implicit, node (0, 9-10) on the centreline ahead of the bow set the step on the 20k and 45k
    // Wigley grids, and with that column local, node (1, 10) set it on 45k at 2.5e-3 L/U, under the
    // flow's 3.7e-3. A steady surface is unchanged (the 45k bench's Ct, Cf and Cp within 0.6 % of
    // one local column's), and their transient lags. 0 keeps them explicit.
    int localStepPoleColumns = 2;
    // Rate (in U / L) at which the downstream outlet brings the basin's mean level back to the
    // undisturbed one: the outlet lets out kappa A_s eta of volume per unit time, eta the mean
    // level over the surface's plan area A_s (surfaceLevel). The outlet's flux is thus set, not
    // pressure-driven: an outlet held at P = 0 formed a manometer with the open surface, whose
    // mean level swung by +-0.7e-3 L about -1.4e-3 L with a period of 2.5-3.9 L/U (R = 2-4.5 L,
    // Fn 0.316), and with it Ct and the hull's vertical force. 5 (a time constant of 0.2 L/U) holds
    // the towed Wigley's mean level within about 1e-4 L of zero against what the damping zone and the
    // kinematic condition add or take (1 let it stray by 2-5e-4 L).
    double levelRelaxationRate = 5.0;
};

struct TankModel {
    HullSurface hull;
    ReferenceScales scales;  // L and U: Fn = U / sqrt(g L), Re = U L / nu
    // Towing speed over U: 1 for a towing run, 0 for still water (the scales then only fix the
    // units and Fn the strength of gravity).
    double towSpeed = 1.0;
    // The carriage starts from rest and reaches towSpeed over startupTime (in L / U) along
    // 0.5 (1 - cos(pi t / startupTime)): an impulsive start throws up a bow wave over the deck.
    double startupTime = 1.0;
    // referenceLength_m is set from scales, nodes non-dimensional. The stations are spaced no
    // closer than 0.01 FP-AP at the ends: the cells between a stem and its pole line set the
    // time step (a cosine spacing of 60 stations puts the first at 7e-4).
    OOGridOptions grid = [] {
        OOGridOptions o;
        o.waterline.endStationSpacing = 0.02;
        return o;
    }();
    // The grid moves every step, and with it the pressure matrix: its AMG hierarchy is renewed
    // every 10th step (SchemeOptions::pressurePreconditionerReuse; the set-up was a quarter of a
    // 45k-cell Wigley step), which makes every 10th step a restart point (restartPoint).
    SchemeOptions scheme = [] {
        SchemeOptions s;
        s.pressurePreconditionerReuse = 10;
        return s;
    }();
    // The wall-normal (k) part of the viscous term implicit (SchemeOptions::implicitViscousDirection):
    // the first cell at y+ ~ 1 would otherwise limit the step, not the flow.
    bool implicitWallNormalViscosity = true;
    // The girthwise (j) part implicit too (SchemeOptions::secondImplicitViscousDirection): the
    // girth lines crowd towards the waterline, and under the surface of the wake the eddy
    // viscosity would otherwise set the step (9.9e-4 L/U on the 180k-cell Wigley grid, against
    // the flow's Courant limit of 1.7e-3).
    bool implicitGirthwiseViscosity = true;
    // With it, the wall-normal convection relative to the grid implicit and first-order upwind
    // through the k-faces inside the inner layer of the boundary layer, nominal wall distance
    // y+ < implicitConvectionYPlus (ITTC-1957 friction velocity, wallNormalNodeDistances on a
    // line of the outer radius; SchemeOptions::implicitConvectionFaces): the pole cells at an
    // overhanging bow or stern, where the grid slides along the curved hull, would otherwise hold
    // the step near 1e-5 L/U. A criterion in wall units rather than a count of faces: there the
    // eddy viscosity (kappa u_tau y, 40 nu at y+ 100) dwarfs first-order upwinding's numerical
    // diffusion |w| dn / 2 (below nu for the wall-normal w ~ 1e-3 U of a steady boundary layer),
    // while on a coarse grid whose first cells reach into the outer flow no face qualifies.
    double implicitConvectionYPlus = 100.0;
    // The wedge cells round the pole lines ahead of the stem and behind the stern, the first and
    // last implicitPoleLayers cell layers of i, with their convection and viscous terms implicit
    // and out of the time-step limit (SchemeOptions::implicitEndLayers, a deferred correction):
    // the stem splits the flow girthwise through cells whose girthwise width vanishes at the pole,
    // and on the 20k-cell Wigley grid their Courant limit held the step at 7.5e-4 L/U, 6.5 times
    // below the rest of the grid. On (1) by default, with localStepPoleColumns: the 20k Wigley
    // reaches its steady state 6 times sooner, and at one time step the loads are the explicit
    // scheme's (Cp within 0.1 %); the larger step itself moves the 5.8k Wigley's Cp by about 1 %
    // (docs/validation.md). 0 keeps the whole grid explicit (session numerics.pole_layers).
    int implicitPoleLayers = 1;
    // The eddy viscosity on the hull's grid lines (k from the hull), recomputed before every
    // flow step: laminar, Baldwin-Lomax, Smagorinsky or the paper's Eq. 11 hybrid (whose blend
    // follows the hull's sectional-area curve).
    turbulence::TurbulenceOptions turbulence = [] {
        turbulence::TurbulenceOptions t;
        t.model = turbulence::TurbulenceModel::Laminar;
        return t;
    }();
    TankFreeSurfaceOptions freeSurface;
    Attitude attitude;  // the attitude at t = 0 (ground frame, metres)
    // The prescribed attitude at time t [s] relative to the carriage (the towed distance is added
    // to its origin); empty: the attitude stays fixed.
    std::function<Attitude(double time_s)> prescribedAttitude;
    Vec3 centreOfGravity = Vec3::Zero();  // hull-fixed [m]: the moment reference
    // Upper bound of the time step / (L / U); the wave speed limits it in still water.
    double maxTimeStep = 0.02;
};

// Everything a run needs to resume.
struct TankState {
    Attitude attitude;
    // Heights h / L on the nodes of the starboard (j = 0) and port (j = nj) free-surface sheets of
    // the O-O grid, sheet node (a, b) = grid node (i = b, k = a); x, y / L of those nodes.
    FreeSurfaceSheet starboard, port;
    FlowState flow;  // grid, velocity, P, fluxes at `time`
    double time = 0.0;  // t U / L
    long step = 0;
    // (t U / L, Ct) over the last two steady-state windows of a towing run (updateSteadyWindow).
    std::vector<std::array<double, 2>> resistanceWindow;
};

// Hull loads with the resistance coefficients on 0.5 rho U^2 S, S the wetted area at rest.
struct TankForces {
    HullLoads loads;           // non-dimensional (rho U^2 L^2, rho U^2 L^3)
    double restWettedArea = 0.0;  // S / L^2
    double ct = 0.0, cf = 0.0, cp = 0.0;  // resistance -F_x (towed along +x)
    Vec3 force_n = Vec3::Zero(), moment_nm = Vec3::Zero();  // SI
};

struct TankPhaseTimings {
    double regenerateGrid = 0.0, flowStep = 0.0, updateFreeSurface = 0.0, computeForces = 0.0;
};

struct TankTimeStepLimit {
    double timeStep = 0.0;
    std::string reason;  // which limit sets it, and where
};

struct TankStepReport {
    double timeStep = 0.0;
    std::string timeStepLimit;  // what set timeStep when step() chose it; empty when given
    double maxCourant = 0.0;
    double maxDivergence = 0.0;
    int pressureIterations = 0;
    double maxVelocity = 0.0;        // max |u| / U over the cells
    double maxSurfaceHeight = 0.0;   // max |h| / L
    double meanSurfaceLevel = 0.0;   // h / L averaged over the free surface's plan area (sheetLevel)
    TankPhaseTimings seconds;
    TankForces forces;
};

class TowingTank {
public:
    // Throws std::invalid_argument naming the field for an unusable model.
    explicit TowingTank(TankModel model);
    ~TowingTank();
    TowingTank(const TowingTank&) = delete;
    TowingTank& operator=(const TowingTank&) = delete;

    const TankModel& model() const { return model_; }
    double froudeNumber() const { return model_.scales.froudeNumber(); }
    // The k-faces from the hull whose wall-normal convection is implicit: those at nominal
    // y+ < model().implicitConvectionYPlus (0 without implicitWallNormalViscosity).
    int implicitWallNormalConvectionFaces() const { return implicitConvectionFaces_; }
    const FlowSolver& flowSolver() const { return *solver_; }

    // The tank at t = 0: flat surface, water at rest.
    TankState initialState() const;
    // The same with the hull at `attitude` moving as `motion` (a rigid body drives the hull).
    TankState initialState(const Attitude& attitude, const RigidBodyMotion& motion) const;
    // The flow solver's stable step, the free surface's (Eq. 9 transport at the scheme's Courant
    // number) and maxTimeStep, whichever is smallest.
    double stableTimeStep(const TankState& state) const;
    TankTimeStepLimit timeStepLimit(const TankState& state) const;
    // One time step (dt <= 0: stableTimeStep).
    TankStepReport step(TankState& state, double dt = 0.0);
    // One time step of dt > 0 to the hull's attitude `next` [m] and its motion (Eq. 4, non-
    // dimensional) at t + dt given from outside instead of the model's towed attitude: the
    // rigid body's trial state of the coupled step (paper Fig. 2). Its caller steps copies of one
    // state (trial steps, added-mass probes): each such step renews the pressure preconditioner,
    // so that every state it leaves is a restart point.
    TankStepReport stepTo(TankState& state, double dt, const Attitude& next, const RigidBodyMotion& motion);
    // Whether a run resumed from the state at `step` repeats the uninterrupted run bit for bit
    // (FlowSolver::restartPoint: every 10th step with the default scheme); from any other state
    // it agrees to the pressure solver's tolerance.
    bool restartPoint(long step) const;

    // The phases of step(), in order.
    void regenerateGrid(const TankState& state, double dt);
    void flowStep(TankState& state, double dt, TankStepReport& report);
    void updateFreeSurface(TankState& state, double dt);
    TankForces computeForces(const TankState& state) const;

    // The free surface as the grid generator reads it: h [m] at (x, y) [m], interpolated on the
    // sheets (0 beyond the outer rim, the nearest waterline node's height inside the waterplane).
    FreeSurfaceHeight surfaceHeight(const TankState& state) const;
    // The same surface carried along with the hull's horizontal motion (translation and heading)
    // from the state's attitude to `next`: h at the point that holds the same place relative to
    // the hull now. The sheets' h follows their nodes, which travel with the hull (Eq. 9 in its
    // moving-grid form); the grid of t + dt takes its surface this way, so that a wave system at
    // rest relative to the hull gives the grid the heights the nodes carry. Read at the fixed
    // ground point instead, the surface would lag the hull by one step's travel, U dt, and the
    // steady wave resistance would depend on dt (docs/validation.md, "Two faults that made the
    // steady state depend on the time step").
    FreeSurfaceHeight surfaceHeightFollowingHull(const TankState& state, const Attitude& next) const;
    // Bounds of surfaceHeight [m]: the sheets' lowest and highest node (the interpolation stays
    // between them; 0 beyond the rim), for the waterline search to skip h where it cannot matter.
    SurfaceHeightRange surfaceHeightRange(const TankState& state) const;

private:
    // The phases of a step to a given attitude and motion at t + dt.
    void advance(TankState& state, double dt, const Attitude& next, const RigidBodyMotion& motion,
                 TankStepReport& report);
    void regenerateGrid(const TankState& state, const Attitude& next);
    void flowStep(TankState& state, double dt, const RigidBodyMotion& motion, TankStepReport& report);
    Attitude attitudeAt(double time) const;
    double towedDistance(double time) const;  // / L
    RigidBodyMotion hullMotion(double time, double dt) const;
    void updateEddyViscosity(TankState& state) const;

    TankModel model_;
    std::unique_ptr<OOGridGenerator> generator_;
    int implicitConvectionFaces_ = 0;  // implicitWallNormalConvectionFaces(), from the model
    std::unique_ptr<FlowSolver> solver_;
    OOGrid next_;                // the grid regenerateGrid() built for t + dt
    double restWettedArea_ = 0.0;
    // The upright hull's sectional area below z = 0 at stations xs [m] (Eq. 11's s(x)).
    std::vector<double> sectionStations_, sectionAreas_;
    std::size_t starboardPatch_ = 0, portPatch_ = 0;
};

}  // namespace sailtank
