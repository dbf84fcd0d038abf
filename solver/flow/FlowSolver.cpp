#include "solver/flow/FlowSolver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "solver/flow/FiniteVolumeMetrics.hpp"
#include "solver/flow/FlowOperators.hpp"
#include "solver/flow/PressureEquation.hpp"

namespace sailtank {

FlowBlowUp::FlowBlowUp(long step_, GridIndex cell_, std::string quantity_, double value_)
    : std::runtime_error([&] {
          std::ostringstream os;
          os << "flow solver blew up in step " << step_ << " at cell (" << cell_.i << ", " << cell_.j << ", "
             << cell_.k << "): " << quantity_ << " = " << value_;
          return os.str();
      }()),
      step(step_), cell(cell_), quantity(std::move(quantity_)), value(value_) {}

namespace {

using VelocityGhostMaps = GhostMaps<Mat3, Vec3>;

int tangentialCount(const StructuredGrid& g, int d, int t) {
    const int n[3] = {g.ni(), g.nj(), g.nk()};
    return n[(d + 1 + t) % 3];
}

}  // namespace

// One grid level: a private copy of the grid, its metrics and its pressure equation.
struct GridLevel {
    std::unique_ptr<StructuredGrid> grid;
    std::unique_ptr<FiniteVolumeMetrics> metrics;
    std::unique_ptr<PressureEquation> pressure;
    // Dummy-cell maps of this grid, refreshed for the time and body motion of each use.
    VelocityGhostMaps velocity;
    PressureGhostMaps pressureGhosts;
};

// Work arrays kept between steps (no page faults on fresh memory every step).
struct StepWorkspace {
    std::vector<Vec3> u, us, uStar, uNew, increment, gridTransport, gradP, predictorBase;
    std::vector<double> p, pNew, nt, source, courant, div;
    FaceField w, nu, nuT, F;
    FaceVectorField faceU, faceQ;
};

struct FlowSolver::Cache {
    StepWorkspace work;
    std::vector<BoundaryPatch> patches;
    std::array<bool, 3> periodic{};
    std::array<std::array<std::vector<int>, 2>, 3> facePatch;  // patch of each boundary face
    bool prescribedPressure = false;
    bool extrapolatedOutflow = false;  // some patch is an Outflow
    GridLevel current;

    const BoundaryPatch& patchAt(int d, int s, int a, int b, int na) const {
        return patches[std::size_t(facePatch[d][s][std::size_t(a) + std::size_t(na) * b])];
    }

    BoundaryFace face(const StructuredGrid& g, int d, int s, int a, int b, double time,
                      const std::vector<RigidBodyMotion>& bodies, const FlowState& state) const {
        const int na = tangentialCount(g, d, 0);
        std::array<int, 3> f{};
        f[d] = s == 0 ? 0 : (d == 0 ? g.ni() : d == 1 ? g.nj() : g.nk());
        f[(d + 1) % 3] = a;
        f[(d + 2) % 3] = b;
        BoundaryFace out;
        out.centre = g.faceCentre(d, f[0], f[1], f[2]);
        const Vec3& S = g.faceArea(d, f[0], f[1], f[2]);
        out.area = s == 0 ? Vec3(-S) : S;
        const double area = out.area.norm();
        out.normal = area > 0.0 ? Vec3(out.area / area) : Vec3::Zero();
        out.time = time;
        out.bodies = &bodies;
        const std::size_t p = std::size_t(facePatch[d][s][std::size_t(a) + std::size_t(na) * b]);
        if (p < state.patchPressure.size() && !state.patchPressure[p].empty()) {
            const BoundaryPatch& patch = patches[p];
            out.patchPressure = state.patchPressure[p][std::size_t(a - patch.aBegin) +
                                                       std::size_t(patch.aEnd - patch.aBegin) * (b - patch.bBegin)];
        }
        return out;
    }

    // The boundary conditions' velocity dummies at `time` with body motion `bodies` (Eq. 5).
    auto velocityRule(const FiniteVolumeMetrics& m, double time, const std::vector<RigidBodyMotion>& bodies,
                      const FlowState& state) const {
        return [&m, time, &bodies, &state, this](int d, int s, const std::array<int, 3>& cell, int a, int b,
                                                 GhostLink<Mat3, Vec3>& link) {
            const StructuredGrid& g = m.grid();
            const BoundaryFace f = face(g, d, s, a, b, time, bodies, state);
            const VelocityGhost vg = patchAt(d, s, a, b, tangentialCount(g, d, 0)).condition->velocityGhost(f);
            link.add(m.layout()(cell), vg.weight);
            link.offset = vg.offset;
        };
    }

    // The pressure dummies (Eq. 8 on walls; prescribed values on pressure faces).
    auto pressureRule(const FiniteVolumeMetrics& m, double time, const std::vector<RigidBodyMotion>& bodies,
                      const FlowState& state) const {
        return [&m, time, &bodies, &state, this](int d, int s, const std::array<int, 3>& cell, int a, int b,
                                                 GhostLink<double, double>& link) {
            const StructuredGrid& g = m.grid();
            const auto& L = m.layout();
            const BoundaryFace f = face(g, d, s, a, b, time, bodies, state);
            std::array<int, 3> ghost = cell;
            ghost[d] += s == 0 ? -1 : 1;
            const double distance = (m.paddedCentres()[L(ghost)] - m.paddedCentres()[L(cell)]).dot(f.normal);
            const PressureGhost pg = patchAt(d, s, a, b, tangentialCount(g, d, 0)).condition->pressureGhost(f, distance);
            addPressureGhostTerms(m, d, s, cell, pg.weight, pg.offset, f.normal, link);
        };
    }

    const VelocityGhostMaps& velocityMaps(GridLevel& level, double time, const std::vector<RigidBodyMotion>& bodies,
                                          const FlowState& state) const {
        level.velocity.refresh(velocityRule(*level.metrics, time, bodies, state));
        return level.velocity;
    }
    const PressureGhostMaps& pressureMaps(GridLevel& level, double time, const std::vector<RigidBodyMotion>& bodies,
                                          const FlowState& state) const {
        level.pressureGhosts.refresh(pressureRule(*level.metrics, time, bodies, state));
        return level.pressureGhosts;
    }

    // Eddy viscosity dummies: mirrored to zero at solid walls, copied elsewhere.
    PressureGhostMaps eddyViscosityMaps(const FiniteVolumeMetrics& m) const {
        const StructuredGrid& g = m.grid();
        return buildGhostMaps<double, double>(
            m.layout(), periodic,
            [&](int d, int s, const std::array<int, 3>& cell, int a, int b, GhostLink<double, double>& link) {
                const bool wall = patchAt(d, s, a, b, tangentialCount(g, d, 0)).condition->solidWall();
                link.add(m.layout()(cell), wall ? -1.0 : 1.0);
            },
            [](int, int, int, int) { return 0.0; });
    }

    // The flux rule of face (d; i, j, k): interior faces (and periodic seams) count as Periodic.
    FaceFluxRule ruleOfFace(const StructuredGrid& g, int d, int i, int j, int k, bool boundary, int* side) const {
        if (!boundary) return FaceFluxRule::Periodic;
        const int idx[3] = {i, j, k};
        *side = idx[d] == 0 ? 0 : 1;
        return patchAt(d, *side, idx[(d + 1) % 3], idx[(d + 2) % 3], tangentialCount(g, d, 0)).condition->fluxRule();
    }

    // renew: the pressure matrix gets a new preconditioner (PressureSolver::renewPreconditioner).
    GridLevel makeLevel(const StructuredGrid& g, const FlowState& state, PressureSolver& solver,
                        bool renew = false) const {
        GridLevel level;
        level.grid = std::make_unique<StructuredGrid>(g);
        level.metrics = std::make_unique<FiniteVolumeMetrics>(*level.grid, periodic);
        std::array<std::vector<char>, 3> mask;
        for (int d = 0; d < 3; ++d) mask[d].assign(g.faceCount(d), 0);
        const StructuredGrid& lg = *level.grid;
        forEachFace(*level.metrics, [&](int d, int i, int j, int k, bool boundary) {
            int side = 0;
            const FaceFluxRule r = ruleOfFace(lg, d, i, j, k, boundary, &side);
            mask[d][lg.faceIndex(d, i, j, k)] = r == FaceFluxRule::Periodic || r == FaceFluxRule::PressureDriven;
        });
        level.velocity = buildGhostMaps<Mat3, Vec3>(level.metrics->layout(), periodic,
                                                    velocityRule(*level.metrics, state.time, state.bodies, state),
                                                    [](int, int, int, int) -> Vec3 { return Vec3::Zero(); });
        level.pressureGhosts = buildGhostMaps<double, double>(level.metrics->layout(), periodic,
                                                              pressureRule(*level.metrics, state.time, state.bodies, state),
                                                              [](int, int, int, int) { return 0.0; });
        level.pressure =
            std::make_unique<PressureEquation>(*level.metrics, level.pressureGhosts, std::move(mask), !prescribedPressure);
        if (renew) solver.renewPreconditioner();
        solver.setMatrix(level.pressure->matrix(), level.pressure->symmetric());
        return level;
    }
};

FlowSolver::FlowSolver(FlowModel model)
    : model_(std::move(model)), pressureSolver_(makePressureSolver(model_.scheme)), cache_(std::make_unique<Cache>()) {
    Cache& c = *cache_;
    c.patches = model_.resolvedPatches();
    for (int d = 0; d < 3; ++d) {
        c.periodic[d] = model_.periodic(d);
        for (int s = 0; s < 2; ++s) c.facePatch[d][s] = model_.patchOfFaces(GridSide(2 * d + s));
    }
    for (const auto& p : c.patches) {
        c.prescribedPressure = c.prescribedPressure || p.condition->fluxRule() == FaceFluxRule::PressureDriven;
        c.extrapolatedOutflow = c.extrapolatedOutflow || p.condition->fluxRule() == FaceFluxRule::Extrapolated;
    }
    const int d = model_.scheme.implicitViscousDirection;
    if (d < -1 || d > 2 || (d >= 0 && c.periodic[d]))
        throw std::invalid_argument("FlowModel: scheme.implicitViscousDirection must be -1 (none) or a "
                                    "non-periodic grid direction 0, 1 or 2, got " + std::to_string(d));
    const int d2 = model_.scheme.secondImplicitViscousDirection;
    if (d2 < -1 || d2 > 2 || (d2 >= 0 && (c.periodic[d2] || d2 == d)))
        throw std::invalid_argument("FlowModel: scheme.secondImplicitViscousDirection must be -1 (none) or a "
                                    "non-periodic grid direction 0, 1 or 2 other than implicitViscousDirection, got " +
                                    std::to_string(d2));
    const int layers = model_.scheme.implicitEndLayers;
    if (layers < 0 || (layers > 0 && (d == 0 || d2 == 0 || c.periodic[0])))
        throw std::invalid_argument("FlowModel: scheme.implicitEndLayers must be >= 0, and with end layers grid "
                                    "direction 0 must be non-periodic and not an implicit viscous direction, got " +
                                    std::to_string(layers));
}

FlowSolver::~FlowSolver() = default;

void FlowSolver::setPressureSolver(std::unique_ptr<PressureSolver> solver) {
    pressureSolver_ = std::move(solver);
    if (cache_->current.pressure)
        pressureSolver_->setMatrix(cache_->current.pressure->matrix(), cache_->current.pressure->symmetric());
}

FlowState makeFlowState(const FlowModel& model, const StructuredGrid& grid, const std::function<Vec3(const Vec3&)>& u0) {
    if (grid.ni() != model.ni || grid.nj() != model.nj || grid.nk() != model.nk)
        throw std::invalid_argument("makeFlowState: grid size differs from FlowModel (ni, nj, nk)");
    FlowState s;
    s.grid = grid;
    if (s.grid.volumes().size() != s.grid.cellCount()) s.grid.computeMetrics();
    const std::size_t n = grid.cellCount();
    s.velocity.resize(n);
    for (std::size_t c = 0; c < n; ++c) s.velocity[c] = u0(s.grid.centres()[c]);
    s.pressure.assign(n, 0.0);
    s.eddyViscosity.assign(n, 0.0);
    for (int d = 0; d < 3; ++d) {
        s.faceFlux[d].assign(grid.faceCount(d), 0.0);
        const int n0 = grid.ni() + (d == 0), n1 = grid.nj() + (d == 1), n2 = grid.nk() + (d == 2);
        for (int k = 0; k < n2; ++k)
            for (int j = 0; j < n1; ++j)
                for (int i = 0; i < n0; ++i)
                    s.faceFlux[d][grid.faceIndex(d, i, j, k)] =
                        u0(s.grid.faceCentre(d, i, j, k)).dot(s.grid.faceArea(d, i, j, k));
    }
    const auto patches = model.resolvedPatches();
    s.patchPressure.resize(patches.size());
    for (std::size_t p = 0; p < patches.size(); ++p)
        if (const auto* pp = dynamic_cast<const PrescribedPressure*>(patches[p].condition.get()))
            s.patchPressure[p].assign(std::size_t(patches[p].aEnd - patches[p].aBegin) * (patches[p].bEnd - patches[p].bBegin),
                                      pp->initialValue());
    return s;
}

double FlowSolver::stableTimeStep(const FlowState& s) const { return timeStepLimit(s).timeStep; }

TimeStepLimit FlowSolver::timeStepLimit(const FlowState& s) const {
    const StructuredGrid& g = s.grid;
    TimeStepLimit limit;
    limit.timeStep = std::numeric_limits<double>::infinity();
    auto consider = [&](double dt, int i, int j, int k, bool viscous) {
        if (dt < limit.timeStep) limit = {dt, GridIndex{i, j, k}, viscous};
    };
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                if (implicitEndCell(i)) continue;  // implicit convection and orthogonal viscous terms
                const std::size_t c = g.cellIndex(i, j, k);
                double flux = 0.0, area2 = 0.0;
                for (int d = 0; d < 3; ++d)
                    for (int e = 0; e < 2; ++e) {
                        std::array<int, 3> f{i, j, k};
                        f[d] += e;
                        const std::size_t fi = g.faceIndex(d, f[0], f[1], f[2]);
                        if (explicitConvection(d, f[d]))
                            flux += std::abs(s.faceFlux[d][fi] - (s.gridFlux[d].empty() ? 0.0 : s.gridFlux[d][fi]));
                        // The implicit directions have no viscous limit.
                        if (d != model_.scheme.implicitViscousDirection && d != model_.scheme.secondImplicitViscousDirection)
                            area2 += g.faceAreas(d)[fi].squaredNorm();
                    }
                const double V = g.volumes()[c];
                const double nu = 1.0 / model_.reynolds + s.eddyViscosity[c];
                if (flux > 0.0) consider(model_.scheme.courantNumber * 2.0 * V / flux, i, j, k, false);
                consider(model_.scheme.viscousNumber * V * V / (nu * area2), i, j, k, true);
            }
    return limit;
}

std::vector<Mat3> FlowSolver::velocityGradient(const FlowState& s) const {
    Cache& c = *cache_;
    if (!c.current.grid || c.current.grid->nodes() != s.grid.nodes()) c.current = c.makeLevel(s.grid, s, *pressureSolver_);
    const FiniteVolumeMetrics& m = *c.current.metrics;
    const PaddedLayout& L = m.layout();
    const StructuredGrid& g = s.grid;
    std::vector<Vec3> u(L.count(), Vec3::Zero());
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) u[L(i, j, k)] = s.velocity[g.cellIndex(i, j, k)];
    c.velocityMaps(c.current, s.time, s.bodies, s).apply(u);
    std::vector<Mat3> grad(g.cellCount());
    const bool parallelWorth = g.cellCount() >= kParallelMinimum;
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < g.nk(); ++k)
        for (int j = 0; j < g.nj(); ++j)
            for (int i = 0; i < g.ni(); ++i) {
                const auto du = m.cellDifferences(i, j, k, u);
                Mat3 D;  // D(m, r) = d u_r / d xi_m
                for (int q = 0; q < 3; ++q) D.row(q) = du[q].transpose();
                const std::size_t cell = g.cellIndex(i, j, k);
                grad[cell] = (m.cellGradientMetric(cell) * D).transpose();
            }
    return grad;
}

std::vector<double> FlowSolver::divergence(const FlowState& s) const {
    std::vector<double> div;
    faceBalance(s.grid, s.faceFlux, div);
    for (std::size_t c = 0; c < div.size(); ++c) div[c] /= s.grid.volumes()[c];
    return div;
}

StepReport FlowSolver::step(FlowState& state, double dt) { return advance(state, dt, nullptr); }

StepReport FlowSolver::step(FlowState& state, double dt, const GridMotion& next) { return advance(state, dt, &next); }

StepReport FlowSolver::advance(FlowState& s, double dt, const GridMotion* next) {
    Cache& c = *cache_;
    const std::size_t N = s.grid.cellCount();
    const bool parallelWorth = N >= kParallelMinimum;
    if (s.grid.ni() != model_.ni || s.grid.nj() != model_.nj || s.grid.nk() != model_.nk || s.velocity.size() != N ||
        s.pressure.size() != N || s.eddyViscosity.size() != N)
        throw std::invalid_argument("FlowSolver::step: state sizes differ from the FlowModel grid");
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("FlowSolver::step: dt must be finite and > 0");
    if (next && (next->grid.ni() != model_.ni || next->grid.nj() != model_.nj || next->grid.nk() != model_.nk))
        throw std::invalid_argument("FlowSolver::step: next grid differs in size");

    using Clock = std::chrono::steady_clock;
    const auto tStart = Clock::now();
    auto secondsSince = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    // The cached level follows the state's grid.
    const auto sameNodes = [](const StructuredGrid& a, const StructuredGrid& b) {
        return a.nodes().size() == b.nodes().size() &&
               std::memcmp(a.nodes().data(), b.nodes().data(), a.nodes().size() * sizeof(Vec3)) == 0;
    };
    if (!c.current.grid || !sameNodes(*c.current.grid, s.grid)) c.current = c.makeLevel(s.grid, s, *pressureSolver_);
    GridLevel nextLevel;
    if (next) {
        nextLevel = c.makeLevel(next->grid, s, *pressureSolver_, renewPreconditioner_ || restartPoint(s.step));
        renewPreconditioner_ = false;
    }
    GridLevel& L1 = next ? nextLevel : c.current;
    const FiniteVolumeMetrics& mn = *c.current.metrics;
    const FiniteVolumeMetrics& m1 = *L1.metrics;
    const StructuredGrid& gn = *c.current.grid;
    const StructuredGrid& g1 = *L1.grid;
    const std::vector<RigidBodyMotion>& bodies1 = next ? next->bodies : s.bodies;
    const double t1 = s.time + dt;
    const PaddedLayout& L = mn.layout();

    StepWorkspace& ws = c.work;
    auto padded = [&](const auto& field, auto& out, auto fillValue) {
        out.assign(L.count(), fillValue);
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
        for (int k = 0; k < gn.nk(); ++k)
            for (int j = 0; j < gn.nj(); ++j)
                for (int i = 0; i < gn.ni(); ++i) out[L(i, j, k)] = field[gn.cellIndex(i, j, k)];
    };
    auto faceSized = [&](auto& field, auto value) {
        for (int d = 0; d < 3; ++d) field[d].resize(gn.faceCount(d), value);
    };

    // --- Momentum predictor (Eqs. 1, 3) on grid n: relative flux (u - v).S with the grid
    // motion as swept volumes (Rosenfeld & Kwak), so V^{n+1} u* = V^n u^n + dt R.
    FaceField swept;
    if (next) swept = sweptVolumes(gn, g1);
    FaceField& w = ws.w;
    w = s.faceFlux;
    if (next)
        for (int d = 0; d < 3; ++d)
            for (std::size_t f = 0; f < w[d].size(); ++f) w[d][f] -= swept[d][f] / dt;

    std::vector<Vec3>& u = ws.u;
    padded(s.velocity, u, Vec3::Zero().eval());
    c.velocityMaps(c.current, s.time, s.bodies, s).apply(u);

    FaceField& nu = ws.nu;
    FaceField& nuT = ws.nuT;
    faceSized(nu, 0.0);
    const bool turbulent = std::any_of(s.eddyViscosity.begin(), s.eddyViscosity.end(), [](double v) { return v != 0.0; });
    if (turbulent) {
        padded(s.eddyViscosity, ws.nt, 0.0);
        c.eddyViscosityMaps(mn).apply(ws.nt);
        faceSized(nuT, 0.0);
        forEachFace(mn, [&](int d, int i, int j, int k, bool) {
            const auto fc = mn.faceCells(d, i, j, k);
            nuT[d][gn.faceIndex(d, i, j, k)] = 0.5 * (ws.nt[fc.left] + ws.nt[fc.right]);
        });
    }
    for (int d = 0; d < 3; ++d)
        for (std::size_t f = 0; f < nu[d].size(); ++f) nu[d][f] = 1.0 / model_.reynolds + (turbulent ? nuT[d][f] : 0.0);

    FaceVectorField& faceU = ws.faceU;
    FaceVectorField& faceQ = ws.faceQ;
    faceSized(faceU, Vec3::Zero().eval());
    faceSized(faceQ, Vec3::Zero().eval());
    upwindFaceValues(mn, u, w, model_.scheme.upwindDissipation, faceU);
    if (const int d = model_.scheme.implicitViscousDirection; d >= 0 && model_.scheme.implicitConvectionFaces > 0) {
        // The implicit faces' explicit part first-order upwind too, the operator the implicit
        // part inverts: backward Euler upwind there, stable at any Courant number (the third-
        // order face values against a first-order implicit part are not, beyond a few).
        const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
        const int faces = std::min(model_.scheme.implicitConvectionFaces, mn.n(d) + 1);
        for (int b = 0; b < mn.n(e2); ++b)
            for (int a = 0; a < mn.n(e1); ++a)
                for (int q = 0; q < faces; ++q) {
                    std::array<int, 3> at{};
                    at[d] = q, at[e1] = a, at[e2] = b;
                    const std::size_t f = gn.faceIndex(d, at[0], at[1], at[2]);
                    const auto fc = mn.faceCells(d, at[0], at[1], at[2]);
                    faceU[d][f] = w[d][f] >= 0.0 ? u[fc.left] : u[fc.right];
                }
    }
    viscousFluxes(mn, u, nu, turbulent ? &nuT : nullptr, faceQ);
    for (int d = 0; d < 3; ++d) {
        const std::size_t nf = faceQ[d].size();
#pragma omp parallel for schedule(static) if (parallelWorth)
        for (std::size_t f = 0; f < nf; ++f) faceQ[d][f] -= faceU[d][f] * s.faceFlux[d][f];
    }
    std::vector<Vec3>& increment = ws.increment;  // convection + diffusion per unit time, volume-integrated
    faceBalance(gn, faceQ, increment);
    std::vector<Vec3>& gridTransport = ws.gridTransport;
    if (next) {
        for (int d = 0; d < 3; ++d) {
            const std::size_t nf = faceQ[d].size();
#pragma omp parallel for schedule(static) if (parallelWorth)
            for (std::size_t f = 0; f < nf; ++f) faceQ[d][f] = faceU[d][f] * (swept[d][f] / dt);
        }
        faceBalance(gn, faceQ, gridTransport);
    }
    const bool ab2 = model_.scheme.timeScheme == TimeScheme::AdamsBashforth2 && s.previousIncrement.size() == N &&
                     s.previousTimeStep > 0.0;
    const double r = ab2 ? dt / s.previousTimeStep : 0.0;
    std::vector<Vec3>& uStar = ws.uStar;
    uStar.resize(N);
#pragma omp parallel for schedule(static) if (parallelWorth)
    for (std::size_t q = 0; q < N; ++q) {
        Vec3 R = ab2 ? Vec3((1.0 + 0.5 * r) * increment[q] - 0.5 * r * s.previousIncrement[q]) : increment[q];
        if (next) R += gridTransport[q];
        uStar[q] = (gn.volumes()[q] * s.velocity[q] + dt * R) / g1.volumes()[q];
    }
    // The dummy weight of each boundary face of direction d (the diagonal of the condition's
    // weight: -1 at a no-slip wall, +1 at an outlet), for the implicit parts.
    const auto boundaryWeights = [&](int d) {
        std::array<std::vector<Vec3>, 2> weight;
        if (c.periodic[d]) return weight;
        const int na = tangentialCount(g1, d, 0), nb = tangentialCount(g1, d, 1);
        for (int side = 0; side < 2; ++side) {
            weight[side].resize(std::size_t(na) * nb);
            for (int b = 0; b < nb; ++b)
                for (int a = 0; a < na; ++a) {
                    const BoundaryFace bf = c.face(g1, d, side, a, b, t1, bodies1, s);
                    const VelocityGhost vg = c.patchAt(d, side, a, b, na).condition->velocityGhost(bf);
                    weight[side][std::size_t(a) + std::size_t(na) * b] = vg.weight.diagonal();
                }
        }
        return weight;
    };
    const int endLayers = model_.scheme.implicitEndLayers, lineDirection = model_.scheme.implicitViscousDirection,
              secondLineDirection = model_.scheme.secondImplicitViscousDirection;
    std::array<std::array<std::vector<Vec3>, 2>, 3> weight;  // each direction's, once, where needed
    for (int d = 0; d < 3; ++d)
        if (endLayers > 0 || d == lineDirection || d == secondLineDirection) weight[d] = boundaryWeights(d);
    const PressureGhostMaps& pMaps = c.pressureMaps(L1, t1, bodies1, s);
    if (endLayers > 0 || lineDirection >= 0 || secondLineDirection >= 0) {
        // The implicit parts solve for the change of u* - dt grad P^n, the predictor with the
        // lagged pressure gradient (the projection's cell gradient on grid n+1), and leave it out
        // again: a steady state (u^{n+1} = u^n, P^{n+1} = P^n) then makes their increment vanish
        // and is the explicit scheme's at any dt. Against u* alone it would balance
        // R = grad P - dt A grad P.
        std::vector<Vec3>& base = ws.predictorBase;
        padded(s.pressure, ws.p, 0.0);
        pMaps.apply(ws.p);
        cellGradient(m1, ws.p, ws.gradP);
        base.resize(N);
#pragma omp parallel for schedule(static) if (parallelWorth)
        for (std::size_t q = 0; q < N; ++q) base[q] = s.velocity[q] + dt * ws.gradP[q];
        if (endLayers > 0) implicitEndLayerTransport(mn, endLayers, nu, w, g1.volumes(), weight, dt, base, uStar);
        if (lineDirection >= 0)
            implicitLineTransport(mn, lineDirection, nu, w, model_.scheme.implicitConvectionFaces, endLayers,
                                  g1.volumes(), weight[lineDirection], dt, base, uStar);
        if (secondLineDirection >= 0)
            implicitLineTransport(mn, secondLineDirection, nu, w, 0, endLayers, g1.volumes(), weight[secondLineDirection],
                                  dt, base, uStar);
    }

    // --- Face fluxes of u* on grid n+1 (momentum interpolation; boundary rules).
    std::vector<Vec3>& us = ws.us;
    padded(uStar, us, Vec3::Zero().eval());
    c.velocityMaps(L1, t1, bodies1, s).apply(us);
    FaceField& F = ws.F;
    faceSized(F, 0.0);
    forEachFace(m1, [&](int d, int i, int j, int k, bool boundary) {
        const std::size_t f = g1.faceIndex(d, i, j, k);
        const std::size_t right = L(i, j, k), left = right - L.stride(d);
        const Vec3& S = g1.faceAreas(d)[f];
        if (!boundary) {
            F[d][f] = 0.5 * (us[left] + us[right]).dot(S);
            return;
        }
        int side = 0;
        const FaceFluxRule rule = c.ruleOfFace(g1, d, i, j, k, boundary, &side);
        if (rule == FaceFluxRule::Prescribed) {
            const int idx[3] = {i, j, k};
            const int a = idx[(d + 1) % 3], b = idx[(d + 2) % 3];
            const BoundaryFace bf = c.face(g1, d, side, a, b, t1, bodies1, s);
            const double out = c.patchAt(d, side, a, b, tangentialCount(g1, d, 0)).condition->prescribedFlux(bf);
            F[d][f] = side == 0 ? -out : out;
        } else if (rule == FaceFluxRule::Extrapolated) {
            F[d][f] = us[side == 0 ? right : left].dot(S);
        } else {
            F[d][f] = 0.5 * (us[left] + us[right]).dot(S);
        }
    });
    // Global mass balance through the outflow faces: the net flux out through the faces whose
    // flux is not the pressure equation's is corrected to s.outflowTarget (0 when no pressure is
    // prescribed, and the domain conserves mass; under a free surface the caller's choice, such as
    // the towing tank's level-restoring flux).
    if (!c.prescribedPressure || c.extrapolatedOutflow) {
        // Visits every non-periodic boundary face whose flux is not pressure-driven: (face index,
        // outward sign, extrapolated?).
        const auto forEachBoundaryFace = [&](auto&& visit) {
            for (int d = 0; d < 3; ++d)
                for (int side = 0; side < 2; ++side) {
                    if (c.periodic[d]) continue;
                    const int na = tangentialCount(g1, d, 0), nb = tangentialCount(g1, d, 1);
                    for (int b = 0; b < nb; ++b)
                        for (int a = 0; a < na; ++a) {
                            const auto fi = boundaryFaceIndex(m1.layout(), d, side, a, b);
                            const FaceFluxRule rule = c.patchAt(d, side, a, b, na).condition->fluxRule();
                            if (rule == FaceFluxRule::PressureDriven) continue;
                            visit(d, g1.faceIndex(d, fi[0], fi[1], fi[2]), side == 0 ? -1.0 : 1.0,
                                  rule == FaceFluxRule::Extrapolated);
                        }
                }
        };
        double net = c.prescribedPressure ? -s.outflowTarget : 0.0, outflowArea = 0.0;
        forEachBoundaryFace([&](int d, std::size_t f, double sign, bool outflow) {
            net += sign * F[d][f];
            if (outflow) outflowArea += g1.faceAreas(d)[f].norm();
        });
        if (outflowArea > 0.0)
            forEachBoundaryFace([&](int d, std::size_t f, double sign, bool outflow) {
                if (outflow) F[d][f] -= sign * net * g1.faceAreas(d)[f].norm() / outflowArea;
            });
    }

    // --- Pressure equation and projection.
    std::vector<double>& source = ws.source;
    faceBalance(g1, F, source);
    StepReport report;
    report.timeStep = dt;
    for (std::size_t q = 0; q < N; ++q) {
        report.predictedDivergence = std::max(report.predictedDivergence, std::abs(source[q]) / g1.volumes()[q]);
        source[q] /= dt;
    }
    report.momentumSeconds = secondsSince(tStart);
    const auto tPressure = Clock::now();
    std::vector<double>& p = ws.p;
    padded(s.pressure, p, 0.0);
    report.pressure = L1.pressure->solve(source, pMaps, *pressureSolver_, p);
    report.pressureSeconds = secondsSince(tPressure);
    const auto tProjection = Clock::now();
    forEachFace(m1, [&](int d, int i, int j, int k, bool) {
        const std::size_t f = g1.faceIndex(d, i, j, k);
        if (L1.pressure->inMatrix(d, f)) F[d][f] -= dt * L1.pressure->faceGradientFlux(d, i, j, k, p);
    });
    std::vector<Vec3>& gradP = ws.gradP;
    cellGradient(m1, p, gradP);
    std::vector<Vec3>& uNew = ws.uNew;
    std::vector<double>& pNew = ws.pNew;
    std::vector<double>& courant = ws.courant;  // dt sum_f |F_f - dV_f/dt| / (2 V)
    uNew.resize(N);
    pNew.resize(N);
    courant.resize(N);
#pragma omp parallel for collapse(2) schedule(static) if (parallelWorth)
    for (int k = 0; k < g1.nk(); ++k)
        for (int j = 0; j < g1.nj(); ++j)
            for (int i = 0; i < g1.ni(); ++i) {
                const std::size_t q = g1.cellIndex(i, j, k);
                uNew[q] = uStar[q] - dt * gradP[q];
                pNew[q] = p[L(i, j, k)];
                courant[q] = 0.0;
                if (implicitEndCell(i)) continue;
                double total = 0.0;
                for (int d = 0; d < 3; ++d)
                    for (int e = 0; e < 2; ++e) {
                        std::array<int, 3> at{i, j, k};
                        at[d] += e;
                        const std::size_t f = g1.faceIndex(d, at[0], at[1], at[2]);
                        if (explicitConvection(d, at[d])) total += std::abs(F[d][f] - (next ? swept[d][f] / dt : 0.0));
                    }
                courant[q] = dt * total / (2.0 * g1.volumes()[q]);
            }

    // --- Blow-up check before anything is committed: first offending cell in index order.
    std::vector<double>& div = ws.div;
    faceBalance(g1, F, div);
    long bad = long(N);
#pragma omp parallel for schedule(static) reduction(min : bad) if (parallelWorth)
    for (long q = 0; q < long(N); ++q)
        if (!uNew[std::size_t(q)].allFinite() || !std::isfinite(pNew[std::size_t(q)]) ||
            !(courant[std::size_t(q)] <= model_.scheme.blowUpCourant))
            bad = std::min(bad, q);
    if (bad < long(N)) {
        const std::size_t q = std::size_t(bad);
        const GridIndex at{int(q % g1.ni()), int((q / g1.ni()) % g1.nj()), int(q / (std::size_t(g1.ni()) * g1.nj()))};
        if (!uNew[q].allFinite()) throw FlowBlowUp(s.step + 1, at, "velocity", uNew[q].norm());
        if (!std::isfinite(pNew[q])) throw FlowBlowUp(s.step + 1, at, "pressure", pNew[q]);
        throw FlowBlowUp(s.step + 1, at, "Courant number", courant[q]);
    }
    for (std::size_t q = 0; q < N; ++q) {
        report.maxCourant = std::max(report.maxCourant, courant[q]);
        report.maxDivergence = std::max(report.maxDivergence, std::abs(div[q]) / g1.volumes()[q]);
    }

    report.projectionSeconds = secondsSince(tProjection);
    // --- Commit (swap: the old arrays become next step's work arrays).
    s.velocity.swap(uNew);
    s.pressure.swap(pNew);
    s.faceFlux.swap(F);
    s.previousIncrement.swap(increment);
    s.previousTimeStep = dt;
    s.time = t1;
    ++s.step;
    if (next) {
        s.grid = next->grid;
        s.bodies = next->bodies;
        c.current = std::move(nextLevel);
        for (int d = 0; d < 3; ++d) {
            s.gridFlux[d].resize(swept[d].size());
            for (std::size_t f = 0; f < swept[d].size(); ++f) s.gridFlux[d][f] = swept[d][f] / dt;
        }
    } else {
        for (auto& g : s.gridFlux) g.clear();
    }
    return report;
}

}  // namespace sailtank
