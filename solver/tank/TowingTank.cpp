#include "solver/tank/TowingTank.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/flow/FlowSolver.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/grid/OOGrid.hpp"
#include "solver/tank/FreeSurfaceCoupling.hpp"

namespace sailtank {

namespace {

// Plan area and volume above z = 0 of the free surface, both sheets (sheetLevel).
SheetLevel surfaceLevel(const TankState& state) {
    SheetLevel total;
    for (const FreeSurfaceSheet* s : {&state.starboard, &state.port}) {
        const SheetLevel level = sheetLevel(*s);
        total.area += level.area;
        total.volume += level.volume;
    }
    return total;
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("TankModel: " + what);
}

// Inverse of the bilinear map of sheet quad (a, b) at (x, y) by Newton (to round-off): (s, t) in
// [0, 1]^2 when the point lies in the quad.
bool insideQuad(const FreeSurfaceSheet& s, int a, int b, double x, double y, double& h) {
    const std::size_t n00 = s.index(a, b), n10 = s.index(a + 1, b), n01 = s.index(a, b + 1),
                      n11 = s.index(a + 1, b + 1);
    const Eigen::Vector2d p00(s.x[n00], s.y[n00]), p10(s.x[n10], s.y[n10]), p01(s.x[n01], s.y[n01]),
        p11(s.x[n11], s.y[n11]);
    // A bilinear quad's edges are straight: a point clearly outside one edge of a convex quad
    // is not in it (the margin is far wider than the tolerance below), no Newton needed.
    {
        const Eigen::Vector2d q(x, y);
        const Eigen::Vector2d c[4] = {p00, p10, p11, p01};
        double side[4], turn[4];
        for (int e = 0; e < 4; ++e) {
            const Eigen::Vector2d edge = c[(e + 1) % 4] - c[e], next = c[(e + 2) % 4] - c[(e + 1) % 4];
            side[e] = edge.x() * (q.y() - c[e].y()) - edge.y() * (q.x() - c[e].x());
            turn[e] = edge.x() * next.y() - edge.y() * next.x();
        }
        const bool convex = (turn[0] > 0 && turn[1] > 0 && turn[2] > 0 && turn[3] > 0) ||
                            (turn[0] < 0 && turn[1] < 0 && turn[2] < 0 && turn[3] < 0);
        if (convex) {
            const double orientation = turn[0] > 0 ? 1.0 : -1.0;
            for (int e = 0; e < 4; ++e) {
                const double len2 = (c[(e + 1) % 4] - c[e]).squaredNorm();
                if (orientation * side[e] < -1e-6 * len2) return false;
            }
        }
    }
    Eigen::Vector2d st(0.5, 0.5);
    for (int it = 0; it < 8; ++it) {
        const double u = st.x(), v = st.y();
        const Eigen::Vector2d p = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + (1 - u) * v * p01 + u * v * p11;
        Eigen::Matrix2d J;
        J.col(0) = (1 - v) * (p10 - p00) + v * (p11 - p01);
        J.col(1) = (1 - u) * (p01 - p00) + u * (p11 - p10);
        if (std::abs(J.determinant()) < 1e-300) return false;
        const Eigen::Vector2d step = J.inverse() * (p - Eigen::Vector2d(x, y));
        st -= step;
        if (step.cwiseAbs().maxCoeff() < 1e-14) break;  // converged: further steps change nothing
    }
    const double tol = 1e-9;
    if (st.x() < -tol || st.x() > 1 + tol || st.y() < -tol || st.y() > 1 + tol) return false;
    const double u = std::clamp(st.x(), 0.0, 1.0), v = std::clamp(st.y(), 0.0, 1.0);
    h = (1 - u) * (1 - v) * s.h[n00] + u * (1 - v) * s.h[n10] + (1 - u) * v * s.h[n01] + u * v * s.h[n11];
    return true;
}

// h on the two sheets at any (x, y) / L: quads found through a uniform bucket grid, refined where
// they crowd (the cells next to the hull are y+ ~ 1 thin: hundreds of quads fall into the
// buckets there), and inside the waterplane interpolated across the beam between the waterlines.
class SheetHeightField {
public:
    // overhangs: FP and AP lie on an overhang's bottom line (see waterlineAt).
    SheetHeightField(const FreeSurfaceSheet& starboard, const FreeSurfaceSheet& port, Eigen::Vector2d centre,
                     double radius, std::array<bool, 2> overhangs)
        : sheets_{&starboard, &port}, centre_(centre), radius_(radius), overhangs_(overhangs) {
        flat_ = std::all_of(starboard.h.begin(), starboard.h.end(), [](double v) { return v == 0.0; }) &&
                std::all_of(port.h.begin(), port.h.end(), [](double v) { return v == 0.0; });
        if (flat_) return;
        for (int sh = 0; sh < 2; ++sh) {
            const FreeSurfaceSheet& s = *sheets_[sh];
            for (int b = 0; b < s.nb; ++b)
                for (int a = 0; a < s.na; ++a) {
                    Quad q{sh, a, b, 1e300, -1e300, 1e300, -1e300};
                    for (int db = 0; db < 2; ++db)
                        for (int da = 0; da < 2; ++da) {
                            const std::size_t m = s.index(a + da, b + db);
                            q.x0 = std::min(q.x0, s.x[m]), q.x1 = std::max(q.x1, s.x[m]);
                            q.y0 = std::min(q.y0, s.y[m]), q.y1 = std::max(q.y1, s.y[m]);
                        }
                    quads_.push_back(q);
                }
        }
        std::vector<int> all(quads_.size());
        for (std::size_t q = 0; q < all.size(); ++q) all[q] = int(q);
        const int n = std::max(1, int(std::sqrt(double(quads_.size() / 2))));
        coarse_.build(quads_, all, centre - Eigen::Vector2d(radius, radius), 2.0 * radius / n, n);
        fineOf_.assign(coarse_.bucketCount(), -1);
        for (std::size_t c = 0; c < coarse_.bucketCount(); ++c) {
            const int count = coarse_.start[c + 1] - coarse_.start[c];
            if (count <= kFineAbove) continue;
            const std::vector<int> items(coarse_.items.begin() + coarse_.start[c], coarse_.items.begin() + coarse_.start[c + 1]);
            const int m = int(std::ceil(std::sqrt(count / double(kFineAbove / 4))));
            const Eigen::Vector2d lo = coarse_.lo + coarse_.cell * Eigen::Vector2d(double(c % n), double(c / n));
            fineOf_[c] = int(fine_.size());
            fine_.emplace_back().build(quads_, items, lo, coarse_.cell / m, m);
        }
        // The hull's axis in plan: from the AP pole to the FP pole (the b = nb and b = 0 rows
        // start there; both sheets share them).
        const FreeSurfaceSheet& st = *sheets_[0];
        const Eigen::Vector2d fp(st.x[st.index(0, 0)], st.y[st.index(0, 0)]);
        apPole_ = Eigen::Vector2d(st.x[st.index(0, st.nb)], st.y[st.index(0, st.nb)]);
        axis_ = (fp - apPole_).normalized();
        for (int sh = 0; sh < 2; ++sh) {
            const FreeSurfaceSheet& sheet = *sheets_[sh];
            Waterline& w = waterlines_[sh];
            for (int b = 0; b <= sheet.nb; ++b) {
                const std::size_t m = sheet.index(0, b);
                const Eigen::Vector2d along = plan(sheet.x[m], sheet.y[m]);
                w.xi.push_back(along.x()), w.eta.push_back(along.y()), w.h.push_back(sheet.h[m]);
            }
            for (int b = 0; b < sheet.nb; ++b) w.monotone = w.monotone && w.xi[b + 1] <= w.xi[b];
        }
    }

    double operator()(double x, double y) const {
        if (flat_) return 0.0;
        if ((Eigen::Vector2d(x, y) - centre_).norm() >= radius_) return 0.0;
        double h = 0.0;
        const std::size_t c = coarse_.bucket(x, y);
        const Buckets& grid = fineOf_[c] < 0 ? coarse_ : fine_[fineOf_[c]];
        const std::size_t cell = fineOf_[c] < 0 ? c : grid.bucket(x, y);
        for (int k = grid.start[cell]; k < grid.start[cell + 1]; ++k) {
            const Quad& q = quads_[grid.items[k]];
            if (x >= q.x0 && x <= q.x1 && y >= q.y0 && y <= q.y1 && insideQuad(*sheets_[q.sheet], q.a, q.b, x, y, h))
                return h;
        }
        return waterplaneHeight(x, y);
    }

private:
    struct Quad {
        int sheet, a, b;
        double x0, x1, y0, y1;  // bounding box
    };
    // Quads by bucket of a uniform n x n grid of square cells from `lo` (compressed rows).
    struct Buckets {
        Eigen::Vector2d lo = Eigen::Vector2d::Zero();
        double cell = 1.0;
        int n = 1;
        std::vector<int> start, items;
        std::size_t bucketCount() const { return std::size_t(n) * n; }
        int index(double v, int axis) const { return std::clamp(int((v - lo[axis]) / cell), 0, n - 1); }
        std::size_t bucket(double x, double y) const { return std::size_t(index(x, 0)) + std::size_t(n) * index(y, 1); }
        void build(const std::vector<Quad>& quads, const std::vector<int>& subset, Eigen::Vector2d lo_, double cell_, int n_) {
            lo = lo_, cell = cell_, n = n_;
            start.assign(bucketCount() + 1, 0);
            auto visit = [&](const Quad& q, auto&& f) {
                for (int by = index(q.y0, 1); by <= index(q.y1, 1); ++by)
                    for (int bx = index(q.x0, 0); bx <= index(q.x1, 0); ++bx) f(std::size_t(bx) + std::size_t(n) * by);
            };
            for (int q : subset) visit(quads[q], [&](std::size_t b) { ++start[b + 1]; });
            for (std::size_t b = 0; b < bucketCount(); ++b) start[b + 1] += start[b];
            items.resize(start.back());
            std::vector<int> fill(start.begin(), start.end() - 1);
            for (int q : subset) visit(quads[q], [&](std::size_t b) { items[fill[b]++] = q; });  // in quad order
        }
    };
    // A waterline in the hull's plan axes: xi along the axis from the AP pole, eta across it; from
    // the FP pole (b = 0) to the AP pole (b = nb).
    struct Waterline {
        std::vector<double> xi, eta, h;
        bool monotone = true;  // xi falling with b, as it does unless the waterline doubles back
    };
    static constexpr int kFineAbove = 32;

    Eigen::Vector2d plan(double x, double y) const {
        const Eigen::Vector2d d = Eigen::Vector2d(x, y) - apPole_;
        return {d.dot(axis_), axis_.x() * d.y() - axis_.y() * d.x()};
    }

    // The point of waterline w at xi (eta, h), linear along its segments; the poles beyond the ends.
    // Where the waterline doubles back the segment across xi nearest to eta wins. On the end
    // segment of an overhang h keeps the pole's height over the half next to FP or AP and ramps
    // to the station's over the other half: where the waterlines converge onto the bottom line
    // their heights are the bottom's own, so a ramp reaching the pole runs parallel to the bottom
    // line and leaves the end point's crossing undetermined (on the heeled IACC's counter, 0.23
    // against 0.22: AP jumped 4e-4 L fore and aft on alternate steps and held dt at 5e-5 L / U).
    // At a stem the waterlines meet on the end section, and the ramp stays linear.
    std::pair<double, double> waterlineAt(const Waterline& w, double xi, double eta) const {
        const int nb = int(w.xi.size()) - 1;
        auto at = [&](int b) {
            const double t = w.xi[b] == w.xi[b + 1] ? 0.0 : std::clamp((xi - w.xi[b]) / (w.xi[b + 1] - w.xi[b]), 0.0, 1.0);
            const double th = b == 0 && overhangs_[0]        ? std::max(0.0, 2.0 * t - 1.0)
                              : b == nb - 1 && overhangs_[1] ? std::min(1.0, 2.0 * t)
                                                             : t;
            return std::pair{(1 - t) * w.eta[b] + t * w.eta[b + 1], (1 - th) * w.h[b] + th * w.h[b + 1]};
        };
        if (xi >= w.xi.front()) return {w.eta.front(), w.h.front()};
        if (xi <= w.xi.back()) return {w.eta.back(), w.h.back()};
        if (w.monotone) {
            const auto it = std::lower_bound(w.xi.begin(), w.xi.end(), xi, std::greater<>());
            return at(std::max(0, int(it - w.xi.begin()) - 1));
        }
        std::pair<double, double> best{w.eta.front(), w.h.front()};
        double distance = std::numeric_limits<double>::infinity();
        for (int b = 0; b < nb; ++b)
            if (std::min(w.xi[b], w.xi[b + 1]) <= xi && xi <= std::max(w.xi[b], w.xi[b + 1])) {
                const auto p = at(b);
                if (std::abs(p.first - eta) < distance) distance = std::abs(p.first - eta), best = p;
            }
        return best;
    }

    // Inside the waterplane (the hull's waterline probes) there is no water: h is interpolated
    // linearly across the beam between the two waterlines at the same station of the plan axis.
    // Continuous with the sheets at both waterlines, so that the grid generator's finite-difference
    // slopes stay bounded, and with no cross slope of its own where the two waterlines carry the same
    // height: the lateral position of FP and AP, where the waterlines meet (on a spoon bow the
    // section is flat there), then follows the water alone. The nearest waterline point instead gave
    // the field a cross slope from the pole's own lateral offset, which moved the pole across on the
    // next step and back on the one after: a two-step oscillation of fixed size that drove the
    // Courant limit of the pole cells to zero on the IACC hull.
    double waterplaneHeight(double x, double y) const {
        const Eigen::Vector2d p = plan(x, y);
        const auto [etaS, hS] = waterlineAt(waterlines_[0], p.x(), p.y());
        const auto [etaP, hP] = waterlineAt(waterlines_[1], p.x(), p.y());
        const double beam = etaP - etaS;
        if (std::abs(beam) < 1e-300) return 0.5 * (hS + hP);
        const double t = std::clamp((p.y() - etaS) / beam, 0.0, 1.0);
        return (1 - t) * hS + t * hP;
    }

    std::array<const FreeSurfaceSheet*, 2> sheets_;
    Eigen::Vector2d centre_;
    double radius_;
    bool flat_ = true;
    std::vector<Quad> quads_;
    Buckets coarse_;
    std::vector<int> fineOf_;  // per coarse bucket: its refinement in fine_, or -1
    std::vector<Buckets> fine_;
    std::array<Waterline, 2> waterlines_;  // starboard, port
    std::array<bool, 2> overhangs_;        // FP, AP on an overhang's bottom line
    Eigen::Vector2d apPole_ = Eigen::Vector2d::Zero(), axis_ = Eigen::Vector2d::UnitX();
};

// Centre and radius of the outer hemisphere of an O-O grid from its nodes (k = nk ring).
std::pair<Eigen::Vector2d, double> outerRim(const StructuredGrid& g) {
    const Vec3 fore = g.node(0, 0, g.nk()), aft = g.node(g.ni(), 0, g.nk());
    const Vec3 c = 0.5 * (fore + aft);
    return {Eigen::Vector2d(c.x(), c.y()), 0.5 * (fore - aft).norm()};
}

// The k-faces at nominal y+ < implicitConvectionYPlus (TankModel::implicitConvectionYPlus).
int innerLayerFaces(const TankModel& m) {
    if (!m.implicitWallNormalViscosity) return 0;
    const double inner = m.implicitConvectionYPlus * firstCellHeightForYPlus(1.0, m.scales.reynoldsNumber());
    const std::vector<double> y = wallNormalNodeDistances(m.grid, m.grid.outerRadius);
    return int(std::find_if(y.begin(), y.end(), [inner](double d) { return d >= inner; }) - y.begin());
}

}  // namespace

TowingTank::TowingTank(TankModel model) : model_(std::move(model)) {
    require(model_.scales.length_m > 0.0, "scales.length_m must be > 0 (the hull's length L)");
    require(model_.scales.speed_mps > 0.0, "scales.speed_mps must be > 0 (the reference speed U)");
    require(model_.towSpeed >= 0.0, "towSpeed must be >= 0 (stream speed over U)");
    require(model_.maxTimeStep > 0.0, "maxTimeStep must be > 0");
    require(model_.startupTime >= 0.0, "startupTime must be >= 0 (in L / U)");
    require(model_.freeSurface.dampingStart > 0.0 && model_.freeSurface.dampingStart < 1.0,
            "freeSurface.dampingStart must be in (0, 1) (fraction of the outer radius)");
    require(model_.freeSurface.dampingStrength >= 0.0, "freeSurface.dampingStrength must be >= 0");
    require(model_.freeSurface.wallLayer >= 0.0, "freeSurface.wallLayer must be >= 0 (in L)");
    require(model_.freeSurface.levelRelaxationRate >= 0.0, "freeSurface.levelRelaxationRate must be >= 0 (in U / L)");
    require(model_.freeSurface.localStepPoleColumns >= 0 && 2 * model_.freeSurface.localStepPoleColumns <= model_.grid.ni,
            "freeSurface.localStepPoleColumns must be >= 0 and at most half the grid's ni");
    require(model_.implicitConvectionYPlus >= 0.0, "implicitConvectionYPlus must be >= 0 (wall units)");
    require(model_.implicitPoleLayers >= 0 && 2 * model_.implicitPoleLayers < model_.grid.ni,
            "implicitPoleLayers must be >= 0 and leave cells between the two poles (2 layers < grid.ni)");
    model_.grid.referenceLength_m = model_.scales.length_m;
    model_.grid.nondimensional = true;
    generator_ = std::make_unique<OOGridGenerator>(model_.hull, model_.grid);
    implicitConvectionFaces_ = innerLayerFaces(model_);

    FlowModel flow;
    flow.ni = model_.grid.ni;
    flow.nj = model_.grid.nj;
    flow.nk = model_.grid.nk;
    flow.reynolds = model_.scales.reynoldsNumber();
    flow.scheme = model_.scheme;
    flow.scheme.implicitEndLayers = model_.implicitPoleLayers;
    if (model_.implicitWallNormalViscosity) {
        flow.scheme.implicitViscousDirection = 2;
        flow.scheme.implicitConvectionFaces = implicitConvectionFaces_;
    }
    if (model_.implicitGirthwiseViscosity) flow.scheme.secondImplicitViscousDirection = 1;
    auto pole = std::make_shared<SlipWall>();  // the pole faces have zero area: no flux, no force
    flow.patches.push_back({GridSide::iMin, pole});
    flow.patches.push_back({GridSide::iMax, pole});
    flow.patches.push_back({GridSide::kMin, std::make_shared<NoSlipWall>(0)});
    // The hull is towed through water at rest (the ground frame of the paper): the grid travels
    // with it. Outer hemisphere: i is the polar angle from the bow axis, so i < ni / 2 faces
    // upstream, where the undisturbed water enters the grid at rest (u = 0).
    const int half = flow.ni / 2;
    flow.patches.push_back({GridSide::kMax, std::make_shared<Inflow>(Vec3(Vec3::Zero())), 0, half, 0, -1});
    // Downstream an outlet of zero-gradient velocity whose net flux restores the basin's mean
    // level (flowStep, TankFreeSurfaceOptions::levelRelaxationRate).
    flow.patches.push_back({GridSide::kMax, std::make_shared<Outflow>(), half, -1, 0, -1});
    starboardPatch_ = flow.patches.size();
    const auto surface = [this]() -> std::shared_ptr<BoundaryCondition> {
        if (model_.freeSurface.enabled) return std::make_shared<PrescribedPressure>();
        return std::make_shared<SlipWall>();
    };
    flow.patches.push_back({GridSide::jMin, surface()});
    portPatch_ = flow.patches.size();
    flow.patches.push_back({GridSide::jMax, surface()});
    solver_ = std::make_unique<FlowSolver>(flow);

    const Hydrostatics hydro(model_.hull);
    const double L = model_.scales.length_m;
    restWettedArea_ = hydro.compute(model_.attitude, model_.centreOfGravity).wettedArea_m2 / (L * L);

    // Sectional areas of the upright hull below z = 0: the section's polygon with the part above
    // the waterline cut off (shoelace formula).
    const int stations = 101, girth = 400;
    for (int n = 0; n < stations; ++n) {
        const double xs = model_.hull.xsMin() + (model_.hull.xsMax() - model_.hull.xsMin()) * n / (stations - 1);
        double area = 0.0;
        Vec3 prev = model_.hull.point(xs, -0.5 * kPi);
        for (int m = 1; m <= girth; ++m) {
            const Vec3 p = model_.hull.point(xs, -0.5 * kPi + 2.0 * kPi * m / girth);
            area += prev.y() * std::min(p.z(), 0.0) - p.y() * std::min(prev.z(), 0.0);
            prev = p;
        }
        sectionStations_.push_back(xs);
        sectionAreas_.push_back(0.5 * std::abs(area));
    }
}

void TowingTank::updateEddyViscosity(TankState& state) const {
    if (model_.turbulence.model == turbulence::TurbulenceModel::Laminar) return;
    const StructuredGrid& g = state.flow.grid;
    const RigidBodyMotion& body = state.flow.bodies.front();
    std::vector<Vec3> wallVelocity(std::size_t(g.ni()) * g.nj());
    for (int j = 0; j < g.nj(); ++j)
        for (int i = 0; i < g.ni(); ++i)
            wallVelocity[std::size_t(i) + std::size_t(g.ni()) * j] = body.velocityAt(g.faceCentre(2, i, j, 0));
    turbulence::TurbulenceOptions options = model_.turbulence;
    if (options.model == turbulence::TurbulenceModel::Hybrid) {
        // Eq. 11's stations along the hull's heading through FP and AP of the grid (ground frame,
        // x / L), s(x) from the upright sections at the matching hull station.
        const double L = model_.scales.length_m, psi = state.attitude.heading_rad;
        const Vec3 axis(std::cos(psi), std::sin(psi), 0.0);
        const double xFP = axis.dot(g.node(0, 0, 0)), xAP = axis.dot(g.node(g.ni(), 0, 0));
        options.stations.axis = axis;
        options.stations.xFP = xFP;
        options.stations.xAP = xAP;
        options.stations.xMID = 0.5 * (xFP + xAP);
        const double xsFP = axis.dot(state.attitude.toGround(Vec3(model_.hull.xsMax(), 0.0, 0.0))) / L;
        const double xsAP = axis.dot(state.attitude.toGround(Vec3(model_.hull.xsMin(), 0.0, 0.0))) / L;
        options.stations.sectionalArea = [this, xsFP, xsAP](double x) {
            const double u = std::clamp((x - xsAP) / (xsFP - xsAP), 0.0, 1.0);
            const double xs = model_.hull.xsMin() + u * (model_.hull.xsMax() - model_.hull.xsMin());
            const auto hi = std::upper_bound(sectionStations_.begin() + 1, sectionStations_.end() - 1, xs);
            const std::size_t n = std::size_t(hi - sectionStations_.begin());
            const double f = (xs - sectionStations_[n - 1]) / (sectionStations_[n] - sectionStations_[n - 1]);
            return (1.0 - f) * sectionAreas_[n - 1] + f * sectionAreas_[n];
        };
    }
    state.flow.eddyViscosity = turbulence::computeEddyViscosity(g, turbulence::WallSide{}, solver_->velocityGradient(state.flow),
                                                                state.flow.velocity, wallVelocity,
                                                                model_.scales.reynoldsNumber(), options)
                                   .nuT;
}

TowingTank::~TowingTank() = default;

double TowingTank::towedDistance(double time) const {
    // Integral of towSpeed * 0.5 (1 - cos(pi t / T)) up to T, then towSpeed.
    const double T = model_.startupTime;
    if (time >= T) return model_.towSpeed * (0.5 * T + (time - T));
    return model_.towSpeed * 0.5 * (time - T / kPi * std::sin(kPi * time / T));
}

Attitude TowingTank::attitudeAt(double time) const {
    Attitude a = model_.prescribedAttitude ? model_.prescribedAttitude(time * model_.scales.timeScale_s())
                                           : model_.attitude;
    a.origin.x() += towedDistance(time) * model_.scales.length_m;  // towed ahead along +x
    return a;
}

RigidBodyMotion TowingTank::hullMotion(double time, double dt) const {
    // Eq. 4's v_G, omega_G and their rates from the attitude by central differences in time.
    const double L = model_.scales.length_m;
    const Attitude a0 = attitudeAt(time - dt), a1 = attitudeAt(time), a2 = attitudeAt(time + dt);
    RigidBodyMotion m;
    m.centreOfGravity = a1.toGround(model_.centreOfGravity) / L;
    const Vec3 g0 = a0.toGround(model_.centreOfGravity) / L, g2 = a2.toGround(model_.centreOfGravity) / L;
    m.velocity = (g2 - g0) / (2.0 * dt);
    m.acceleration = (g2 - 2.0 * m.centreOfGravity + g0) / (dt * dt);
    auto rate = [&](const Attitude& from, const Attitude& to) {
        const Eigen::AngleAxisd r(to.rotation() * from.rotation().transpose());
        return Vec3(r.axis() * r.angle() / dt);
    };
    const Vec3 w01 = rate(a0, a1), w12 = rate(a1, a2);
    m.angularVelocity = 0.5 * (w01 + w12);
    m.angularAcceleration = (w12 - w01) / dt;
    return m;
}

TankState TowingTank::initialState() const { return initialState(attitudeAt(0.0), hullMotion(0.0, model_.maxTimeStep)); }

TankState TowingTank::initialState(const Attitude& attitude, const RigidBodyMotion& motion) const {
    TankState s;
    s.attitude = attitude;
    const OOGrid og = generator_->generate(s.attitude, [](double, double) { return 0.0; });
    s.flow = makeFlowState(solver_->model(), og.grid, [](const Vec3&) { return Vec3(Vec3::Zero()); });
    s.flow.bodies = {motion};
    s.starboard = sheetOfSide(s.flow.grid, GridSide::jMin);
    s.port = sheetOfSide(s.flow.grid, GridSide::jMax);
    return s;
}

FreeSurfaceHeight TowingTank::surfaceHeight(const TankState& state) const {
    const StructuredGrid& g = state.flow.grid;
    const auto [centre, radius] = outerRim(g);
    const double L = model_.scales.length_m;
    // An end point on an overhang's bottom line lies inside the hull's length; at a stem or a
    // transom it is on the end section (WaterlineSearch::endPoint).
    const HullSurface& hull = model_.hull;
    const auto insideLength = [&](const Vec3& pole, double xsEnd) {
        return std::abs(state.attitude.toHull(L * pole).x() - xsEnd) > 1e-6 * (hull.xsMax() - hull.xsMin());
    };
    const std::array<bool, 2> overhangs{insideLength(g.node(0, 0, 0), hull.xsMax()),
                                        insideLength(g.node(g.ni(), 0, 0), hull.xsMin())};
    auto field = std::make_shared<SheetHeightField>(state.starboard, state.port, centre, radius, overhangs);
    return [field, L](double x, double y) { return L * (*field)(x / L, y / L); };
}

FreeSurfaceHeight TowingTank::surfaceHeightFollowingHull(const TankState& state, const Attitude& next) const {
    // Ground x of a point at x relative to the hull at `next`: Rz(psi_now - psi_next) (x - o_next) + o_now.
    // The headings from the hull's x axis in the horizontal (not the Euler angles, which may
    // represent the same rotation in another way).
    const auto heading = [](const Attitude& a) {
        const Mat3 r = a.rotation();
        return std::atan2(r(1, 0), r(0, 0));
    };
    const double turn = heading(state.attitude) - heading(next);
    const double c = std::cos(turn), s = std::sin(turn);
    const Eigen::Vector2d now = state.attitude.origin.head<2>(), then = next.origin.head<2>();
    return [height = surfaceHeight(state), c, s, now, then](double x, double y) {
        const double dx = x - then.x(), dy = y - then.y();
        return height(now.x() + c * dx - s * dy, now.y() + s * dx + c * dy);
    };
}

SurfaceHeightRange TowingTank::surfaceHeightRange(const TankState& state) const {
    double lowest = 0.0, highest = 0.0;
    for (const FreeSurfaceSheet* s : {&state.starboard, &state.port})
        for (double v : s->h) lowest = std::min(lowest, v), highest = std::max(highest, v);
    // Widened by far more than the round-off of an interpolated height, so that a point the
    // range calls dry or wet is so whatever the last bit of h.
    const double L = model_.scales.length_m, margin = 1e-9;
    return {L * (lowest - margin), L * (highest + margin)};
}

void TowingTank::regenerateGrid(const TankState& state, double dt) { regenerateGrid(state, attitudeAt(state.time + dt)); }

void TowingTank::regenerateGrid(const TankState& state, const Attitude& next) {
    generator_->generate(next, surfaceHeightFollowingHull(state, next), next_, surfaceHeightRange(state));
}

void TowingTank::flowStep(TankState& state, double dt, TankStepReport& report) {
    flowStep(state, dt, hullMotion(state.time + dt, dt), report);
}

void TowingTank::flowStep(TankState& state, double dt, const RigidBodyMotion& motion, TankStepReport& report) {
    const double fn = froudeNumber();
    if (model_.freeSurface.enabled) {
        state.flow.patchPressure[starboardPatch_] = surfacePressure(next_.grid, GridSide::jMin, fn);
        state.flow.patchPressure[portPatch_] = surfacePressure(next_.grid, GridSide::jMax, fn);
    }
    // The basin's volume is kept: besides what the hull's motion displaces (its wall faces'
    // flux), the outlet lets out kappa A_s eta per unit time, so the mean level eta relaxes to the
    // undisturbed one as e^(-kappa t) without a swing.
    const SheetLevel level = surfaceLevel(state);
    state.flow.outflowTarget = model_.freeSurface.levelRelaxationRate * level.volume;
    GridMotion next{next_.grid, {motion}};
    const StepReport r = solver_->step(state.flow, dt, next);
    report.timeStep = r.timeStep;
    report.maxCourant = r.maxCourant;
    report.maxDivergence = r.maxDivergence;
    report.pressureIterations = r.pressure.iterations;
}

void TowingTank::updateFreeSurface(TankState& state, double dt) {
    const StructuredGrid& g = state.flow.grid;
    const auto [centre, radius] = outerRim(g);
    WaveDampingZone damping;
    damping.centre = centre;
    damping.innerRadius = model_.freeSurface.dampingStart * radius;
    damping.outerRadius = radius;
    damping.strength = model_.freeSurface.dampingStrength;
    for (GridSide side : {GridSide::jMin, GridSide::jMax}) {
        FreeSurfaceSheet& sheet = side == GridSide::jMin ? state.starboard : state.port;
        FreeSurfaceSheet moved = sheetOfSide(g, side);
        if (model_.freeSurface.enabled) {
            const auto u = surfaceNodeVelocity(g, side, state.flow.velocity, state.flow.faceFlux);
            const auto v = sheetNodeVelocity(sheet, moved, dt);
            // Eq. 9 following the nodes
            advanceFreeSurface(sheet, u, v, damping, dt, wallLayerRows(moved, model_.freeSurface.wallLayer),
                               model_.freeSurface.localStepPoleColumns, model_.scheme.courantNumber);
            moved.h = sheet.h;
        } else {
            std::fill(moved.h.begin(), moved.h.end(), 0.0);
        }
        sheet = std::move(moved);
    }
    // The pole rows ahead of FP and behind AP (b = 0, nb) belong to both sheets: one height.
    for (int b : {0, state.port.nb})
        for (int a = 0; a <= state.port.na; ++a) {
            const std::size_t m = state.port.index(a, b);
            const double h = 0.5 * (state.port.h[m] + state.starboard.h[m]);
            state.port.h[m] = state.starboard.h[m] = h;
        }
}

TankForces TowingTank::computeForces(const TankState& state) const {
    const StructuredGrid& g = state.flow.grid;
    const double nu = 1.0 / model_.scales.reynoldsNumber();
    const RigidBodyMotion& body = state.flow.bodies.front();
    std::vector<HullFaceSample> faces;
    faces.reserve(std::size_t(g.ni()) * g.nj());
    for (int j = 0; j < g.nj(); ++j)
        for (int i = 0; i < g.ni(); ++i) {
            HullFaceSample f;
            f.centre = g.faceCentre(2, i, j, 0);
            f.area = g.faceArea(2, i, j, 0);  // towards k + 1: out of the hull into the water
            const std::size_t c = g.cellIndex(i, j, 0);
            f.pressure = state.flow.pressure[c];
            const double area = f.area.norm();
            if (area > 0.0) {
                // Wall shear nu du_t/dn from the first cell relative to the wall (the eddy viscosity
                // vanishes at the wall).
                const Vec3 n = f.area / area;
                const double dn = (g.centres()[c] - f.centre).dot(n);
                Vec3 du = state.flow.velocity[c] - body.velocityAt(f.centre);
                du -= du.dot(n) * n;
                if (dn > 0.0) f.viscousTraction = nu * du / dn;
            }
            faces.push_back(f);
        }
    TankForces out;
    out.loads = integrateHullLoads(faces, froudeNumber(), body.centreOfGravity);
    out.restWettedArea = restWettedArea_;
    // Resistance: the force against the towing direction +x, on 0.5 rho U^2 S.
    const double q = 0.5 * restWettedArea_;
    out.ct = -out.loads.force().x() / q;
    out.cf = -out.loads.viscousForce.x() / q;
    out.cp = -out.loads.pressureForce.x() / q;
    out.force_n = out.loads.force() * model_.scales.forceScale_n();
    out.moment_nm = out.loads.moment() * model_.scales.momentScale_nm();
    return out;
}

double TowingTank::stableTimeStep(const TankState& state) const { return timeStepLimit(state).timeStep; }

TankTimeStepLimit TowingTank::timeStepLimit(const TankState& state) const {
    TankTimeStepLimit limit;
    limit.timeStep = model_.maxTimeStep;
    limit.reason = "the model's maxTimeStep";
    const TimeStepLimit flow = solver_->timeStepLimit(state.flow);
    if (flow.timeStep < limit.timeStep) {
        limit.timeStep = flow.timeStep;
        limit.reason = std::string(flow.viscous ? "viscous" : "Courant") + " limit of cell (" +
                       std::to_string(flow.cell.i) + ", " + std::to_string(flow.cell.j) + ", " +
                       std::to_string(flow.cell.k) + ")";
    }
    // Eq. 9's transport on the sheets at the surface Courant number of the scheme; the sheet
    // nodes travel with the hull (their velocity taken as the hull's for this bound).
    const Vec3 carriage = state.flow.bodies.empty() ? Vec3::Zero() : state.flow.bodies.front().velocity;
    for (GridSide side : {GridSide::jMin, GridSide::jMax}) {
        const FreeSurfaceSheet& sheet = side == GridSide::jMin ? state.starboard : state.port;
        const auto u = surfaceNodeVelocity(state.flow.grid, side, state.flow.velocity, state.flow.faceFlux);
        const SurfaceCourant perUnitTime =
            surfaceCourant(sheet, u, std::vector<Vec3>(u.size(), carriage), 1.0,
                           wallLayerRows(sheet, model_.freeSurface.wallLayer), model_.freeSurface.localStepPoleColumns);
        if (perUnitTime.courant > 0.0 && model_.scheme.courantNumber / perUnitTime.courant < limit.timeStep) {
            limit.timeStep = model_.scheme.courantNumber / perUnitTime.courant;
            limit.reason = "free-surface Courant limit at node i = " + std::to_string(perUnitTime.b) +
                           ", k = " + std::to_string(perUnitTime.a) + " of the " +
                           (side == GridSide::jMin ? "starboard" : "port") + " sheet";
        }
    }
    return limit;
}

TankStepReport TowingTank::step(TankState& state, double dt) {
    TankStepReport report;
    if (!(dt > 0.0)) {
        const TankTimeStepLimit limit = timeStepLimit(state);
        dt = limit.timeStep;
        report.timeStepLimit = limit.reason;
    }
    advance(state, dt, attitudeAt(state.time + dt), hullMotion(state.time + dt, dt), report);
    state.attitude = attitudeAt(state.flow.time);
    return report;
}

bool TowingTank::restartPoint(long step) const { return solver_->restartPoint(step); }

TankStepReport TowingTank::stepTo(TankState& state, double dt, const Attitude& next, const RigidBodyMotion& motion) {
    if (!(dt > 0.0)) throw std::invalid_argument("TowingTank::stepTo: the time step must be > 0, got " + std::to_string(dt));
    TankStepReport report;
    solver_->renewPressurePreconditioner();
    advance(state, dt, next, motion, report);
    return report;
}

void TowingTank::advance(TankState& state, double dt, const Attitude& nextAttitude, const RigidBodyMotion& motion,
                         TankStepReport& report) {
    auto t0 = Clock::now();
    regenerateGrid(state, nextAttitude);
    report.seconds.regenerateGrid = secondsSince(t0);
    t0 = Clock::now();
    updateEddyViscosity(state);
    flowStep(state, dt, motion, report);
    report.seconds.flowStep = secondsSince(t0);
    t0 = Clock::now();
    updateFreeSurface(state, dt);
    report.seconds.updateFreeSurface = secondsSince(t0);
    t0 = Clock::now();
    report.forces = computeForces(state);
    report.seconds.computeForces = secondsSince(t0);
    state.attitude = nextAttitude;
    state.time = state.flow.time;
    state.step = state.flow.step;
    for (const Vec3& u : state.flow.velocity) report.maxVelocity = std::max(report.maxVelocity, u.norm());
    for (const FreeSurfaceSheet* s : {&state.starboard, &state.port})
        for (double h : s->h) report.maxSurfaceHeight = std::max(report.maxSurfaceHeight, std::abs(h));
    const SheetLevel level = surfaceLevel(state);
    report.meanSurfaceLevel = level.volume / level.area;
}

}  // namespace sailtank
