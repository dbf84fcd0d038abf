// Verification of the flow solver's discrete operators on distorted curvilinear grids:
// free-stream preservation on a moving, deforming grid (geometric conservation), manufactured
// solutions for convection, diffusion, pressure gradient and the pressure equation (observed
// order), the compact pressure operator (no checkerboard null space) and the projection.
#include <gtest/gtest.h>

#include <random>

#include "FlowTestGrids.hpp"
#include "solver/core/GaussLegendre.hpp"
#include "solver/flow/FlowOperators.hpp"
#include "solver/flow/FlowSolver.hpp"
#include "solver/flow/PressureEquation.hpp"

using namespace sailtank;
using namespace sailtank::flowtest;

namespace {

const std::array<bool, 3> kNotPeriodic{false, false, false};

// d f_c / d x_a by a fourth-order central difference of the analytic field (h = 1e-4): the
// "exact" derivatives of the manufactured solutions, accurate to ~1e-11.
template <class F>
Mat3 jacobianOf(const F& f, const Vec3& x) {
    const double h = 1e-4;
    Mat3 J;  // J(c, a) = d f_c / d x_a
    for (int a = 0; a < 3; ++a) {
        Vec3 e = Vec3::Zero();
        e[a] = h;
        J.col(a) = (8.0 * (f(x + e) - f(x - e)) - (f(x + 2 * e) - f(x - 2 * e))) / (12.0 * h);
    }
    return J;
}

Vec3 manufacturedVelocity(const Vec3& x) {
    return Vec3(std::sin(2 * x.x()) * std::cos(1.5 * x.y()) + 0.3 * x.z(), std::cos(x.x() + x.z()) * std::sin(2 * x.y()),
                0.5 + std::sin(1.7 * x.z() - x.y()) * std::cos(x.x()));
}

double manufacturedPressure(const Vec3& x) {
    return std::cos(2.1 * x.x() + 0.4) * std::sin(1.8 * x.y() + 0.2) * std::cosh(0.9 * x.z());
}

// Padded field with every defined dummy set to the exact value at its centre.
template <class T, class F>
std::vector<T> exactPadded(const FiniteVolumeMetrics& m, const F& f) {
    std::vector<T> out(m.layout().count());
    for (std::size_t p = 0; p < out.size(); ++p) {
        const Vec3& x = m.paddedCentres()[p];
        if constexpr (std::is_same_v<T, double>) out[p] = x.allFinite() ? f(x) : std::nan("");
        else out[p] = x.allFinite() ? Vec3(f(x)) : Vec3::Constant(std::nan(""));
    }
    return out;
}

bool inCore(const StructuredGrid& g, int i, int j, int k, int layers) {
    return i >= layers && j >= layers && k >= layers && i < g.ni() - layers && j < g.nj() - layers && k < g.nk() - layers;
}

void printOrders(const char* what, const std::vector<int>& n, const std::vector<double>& e, double required) {
    std::printf("%s\n  %6s %14s %8s\n", what, "N", "max error", "order");
    for (std::size_t q = 0; q < n.size(); ++q) {
        if (q == 0) std::printf("  %6d %14.6e %8s\n", n[q], e[q], "-");
        else std::printf("  %6d %14.6e %8.3f\n", n[q], e[q], observedOrder(e[q - 1], e[q]));
    }
    const double order = observedOrder(e[e.size() - 2], e.back());
    std::printf("  finest observed order %.3f (required >= %.2f)\n", order, required);
    EXPECT_GE(order, required) << what;
}

}  // namespace

TEST(FlowOperators, FreeStreamPreservedOnMovingDeformingGrid) {
    const int n = 10;
    const Vec3 U(1.0, 0.3, -0.2);
    // The grid translates, its interior breathes and shears: a moving, deforming, distorted grid.
    auto gridAt = [&](double t) {
        return mappedGrid(n, n, n, [&](double a, double b, double c) {
            const double bump = 0.05 * std::sin(3.0 * t) * std::sin(kPi * a) * std::sin(kPi * b) * std::sin(kPi * c);
            return Vec3(distortedUnitCube(a, b, c) + Vec3(0.4 * t + bump, 0.1 * t - bump, 0.6 * bump));
        });
    };
    // Explicit (the paper), and with the implicit wall-normal faces and end layers.
    for (const bool implicit : {false, true}) {
        FlowModel model;
        model.ni = model.nj = model.nk = n;
        model.reynolds = 100.0;
        if (implicit) {
            model.scheme.implicitViscousDirection = 2;
            model.scheme.implicitConvectionFaces = 3;
            model.scheme.implicitEndLayers = 2;
        }
        for (int s = 0; s < 6; ++s) model.patches.push_back(patch(GridSide(s), std::make_shared<Inflow>(U)));
        FlowSolver solver(model);
        FlowState state = makeFlowState(model, gridAt(0.0), [&](const Vec3&) { return U; });
        const double dt = 0.02;
        double worstU = 0.0, worstP = 0.0;
        for (int step = 0; step < 8; ++step) {
            GridMotion next{gridAt(state.time + dt), {}};
            solver.step(state, dt, next);
            for (const Vec3& u : state.velocity) worstU = std::max(worstU, (u - U).cwiseAbs().maxCoeff());
            for (double p : state.pressure) worstP = std::max(worstP, std::abs(p));
        }
        std::printf("free stream on a moving, deforming grid (%d^3, 8 steps, %s): max |u - U| = %.3e, max |P| = %.3e\n",
                    n, implicit ? "implicit wall faces and end layers" : "explicit", worstU, worstP);
        EXPECT_LT(worstU, 1e-12);
        EXPECT_LT(worstP, 1e-10);
    }
}

// The implicit wall-normal convection (implicitLineTransport with relative fluxes, no
// viscosity): applied after an explicit first-order upwind step of the same fluxes, its delta form
// must give exactly the backward-Euler upwind step (V - dt C) u = V un, here at Courant numbers
// of 0.3 to 40 along lines of cells 1e-5 to 0.1 thick (a y+ ~ 1 wall layer), solved densely for
// comparison, each velocity component with its own dummy weights; a steady state (u = un) must
// come back unchanged; only the first faces are implicit.
TEST(FlowOperators, ImplicitLineConvectionIsBackwardEulerUpwind) {
    const int n = 8;
    // Thin cells near k = 0, stretched geometrically away from it.
    StructuredGrid g = mappedGrid(2, 2, n, [](double x, double y, double z) {
        return Vec3(x, y, 0.1 * (std::pow(1e4, z) - 1.0) / (1e4 - 1.0));
    });
    const FiniteVolumeMetrics m(g, kNotPeriodic);
    FaceField flux, nu;
    for (int d = 0; d < 3; ++d) flux[d].assign(g.faceCount(d), 0.0), nu[d].assign(g.faceCount(d), 0.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> sample(-1.0, 1.0);
    for (double& f : flux[2]) f = 0.2 * sample(rng);  // either sign: inflow and outflow both ways
    std::array<std::vector<Vec3>, 2> weight{std::vector<Vec3>(4, Vec3(-1.0, 0.5, 1.0)),
                                            std::vector<Vec3>(4, Vec3(1.0, -0.5, 0.2))};
    std::vector<Vec3> un(g.cellCount());
    for (Vec3& v : un) v = Vec3(sample(rng), sample(rng), sample(rng));
    const double dt = 1e-3;
    double worst = 0.0, largestCourant = 0.0;
    for (int faces : {n + 1, 3}) {
        // The upwind operator C of the implicit faces, densely, per line (a, b) and component q,
        // and the explicit step.
        std::vector<Vec3> u = un, expected(g.cellCount());
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a)
                for (int q3 = 0; q3 < 3; ++q3) {
                    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
                    for (int q = 0; q < n; ++q) {
                        const double low = q < faces ? flux[2][g.faceIndex(2, a, b, q)] : 0.0;
                        const double high = q + 1 < faces ? flux[2][g.faceIndex(2, a, b, q + 1)] : 0.0;
                        // inflow through the low face from q - 1 (the dummy w0 u_0 at the wall)
                        if (low > 0.0) (q > 0 ? C(q, q - 1) : C(q, q)) += low * (q > 0 ? 1.0 : weight[0][0][q3]);
                        else C(q, q) += low;
                        if (high > 0.0) C(q, q) -= high;
                        else (q + 1 < n ? C(q, q + 1) : C(q, q)) -= high * (q + 1 < n ? 1.0 : weight[1][0][q3]);
                        const double V = g.volumes()[g.cellIndex(a, b, q)];
                        largestCourant = std::max(largestCourant, dt * (std::abs(low) + std::abs(high)) / V);
                    }
                    Eigen::MatrixXd M = -dt * C;
                    Eigen::VectorXd U(n);
                    for (int q = 0; q < n; ++q) {
                        M(q, q) += g.volumes()[g.cellIndex(a, b, q)];
                        U[q] = un[g.cellIndex(a, b, q)][q3];
                    }
                    Eigen::MatrixXd V = Eigen::MatrixXd::Zero(n, n);
                    for (int q = 0; q < n; ++q) V(q, q) = g.volumes()[g.cellIndex(a, b, q)];
                    const Eigen::VectorXd explicitStep = U + dt * V.inverse() * C * U;
                    const Eigen::VectorXd backwardEuler = M.fullPivLu().solve(V * U);
                    for (int q = 0; q < n; ++q) {
                        u[g.cellIndex(a, b, q)][q3] = explicitStep[q];
                        expected[g.cellIndex(a, b, q)][q3] = backwardEuler[q];
                    }
                }
        implicitLineTransport(m, 2, nu, flux, faces, 0, g.volumes(), weight, dt, un, u);
        double error = 0.0, scale = 0.0;
        for (std::size_t c = 0; c < u.size(); ++c)
            error = std::max(error, (u[c] - expected[c]).norm()), scale = std::max(scale, expected[c].norm());
        std::printf("implicit faces %d: largest Courant %.3g, |delta form - backward Euler| %.3e (of %.3f)\n", faces,
                    largestCourant, error, scale);
        worst = std::max(worst, error / scale);
        // A steady state is left alone.
        std::vector<Vec3> steady = un;
        implicitLineTransport(m, 2, nu, flux, faces, 0, g.volumes(), weight, dt, un, steady);
        double moved = 0.0;
        for (std::size_t c = 0; c < un.size(); ++c) moved = std::max(moved, (steady[c] - un[c]).norm());
        EXPECT_EQ(moved, 0.0);
    }
    EXPECT_GT(largestCourant, 10.0);
    EXPECT_LT(worst, 1e-12);
}

// The implicit end layers (implicitEndLayerTransport): after an explicit step of the first-order
// upwind convection and orthogonal viscous coupling of every cell, its delta form must give, in
// the end-layer cells, exactly the backward-Euler step of that operator with the cells outside
// explicit, (V - dt C_ee) u_e = V un_e + dt C_eo un_o, and leave the cells outside at the explicit
// step. The reference operator C is assembled densely face by face (the code works cell by cell),
// on a distorted grid with random fluxes of either sign, random viscosities and dummy weights
// (one per velocity component, so that each component has its own operator), end cells ten times
// thinner along i than the rest, Courant numbers up to ~100; with one and two end layers, and a
// periodic j direction. A steady state (u = un) must come back unchanged.
TEST(FlowOperators, ImplicitEndLayersAreBackwardEulerUpwind) {
    const int ni = 7, nj = 5, nk = 4;
    // i nodes at 0, 0.02, 0.04 then evenly to 1 - 0.04, 1 - 0.02, 1: thin cells at both ends.
    auto xi = [&](double a) {
        const double q = a * ni;
        const double edge[] = {0.0, 0.02, 0.04};
        if (q <= 2.0) return edge[int(std::lround(q))];
        if (q >= ni - 2.0) return 1.0 - edge[int(std::lround(ni - q))];
        return 0.04 + (q - 2.0) / (ni - 4.0) * 0.92;
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> sample(-1.0, 1.0);
    double worst = 0.0, largestCourant = 0.0;
    for (const bool periodicJ : {false, true})
        for (const int layers : {1, 2}) {
            const StructuredGrid g = mappedGrid(ni, nj, nk, [&](double a, double b, double c) { return distortedUnitCube(xi(a), b, c); });
            const std::array<bool, 3> periodic{false, periodicJ, false};
            const FiniteVolumeMetrics m(g, periodic);
            const int n[3] = {ni, nj, nk};
            FaceField flux, nu;
            for (int d = 0; d < 3; ++d) {
                flux[d].resize(g.faceCount(d));
                nu[d].resize(g.faceCount(d));
                for (double& f : flux[d]) f = 0.3 * sample(rng);
                for (double& v : nu[d]) v = 0.02 * (1.0 + sample(rng));
            }
            if (periodicJ)  // the seam's two faces are one face
                for (int k = 0; k < nk; ++k)
                    for (int i = 0; i < ni; ++i)
                        flux[1][g.faceIndex(1, i, nj, k)] = flux[1][g.faceIndex(1, i, 0, k)],
                        nu[1][g.faceIndex(1, i, nj, k)] = nu[1][g.faceIndex(1, i, 0, k)];
            std::array<std::array<std::vector<Vec3>, 2>, 3> weight;
            for (int d = 0; d < 3; ++d)
                for (auto& side : weight[d]) {
                    side.resize(std::size_t(n[(d + 1) % 3]) * n[(d + 2) % 3]);
                    for (Vec3& w : side) w = Vec3(sample(rng), sample(rng), sample(rng));
                }
            // C of each component face by face: the face between cells L and R (a dummy w x beyond
            // a boundary, w the component's weight).
            const Eigen::Index N = Eigen::Index(g.cellCount());
            std::array<Eigen::MatrixXd, 3> C;
            for (auto& Cq : C) Cq = Eigen::MatrixXd::Zero(N, N);
            for (int d = 0; d < 3; ++d)
                for (int k = 0; k <= nk - (d != 2); ++k)
                    for (int j = 0; j <= nj - (d != 1); ++j)
                        for (int i = 0; i <= ni - (d != 0); ++i) {
                            std::array<int, 3> at{i, j, k}, left = at;
                            if (periodic[d] && at[d] == n[d]) continue;  // the seam, visited at index 0
                            const std::size_t f = g.faceIndex(d, i, j, k);
                            const double phi = flux[d][f], c = std::max(0.0, nu[d][f] * m.faceAlpha(d, f)[d]);
                            left[d] -= 1;
                            if (periodic[d] && left[d] < 0) left[d] += n[d];
                            const bool hasLeft = left[d] >= 0, hasRight = at[d] < n[d];
                            const int a = at[(d + 1) % 3], b = at[(d + 2) % 3];
                            for (int q = 0; q < 3; ++q) {
                                Eigen::MatrixXd& Cq = C[std::size_t(q)];
                                if (hasLeft && hasRight) {
                                    const Eigen::Index L = Eigen::Index(g.cellIndex(left[0], left[1], left[2]));
                                    const Eigen::Index R = Eigen::Index(g.cellIndex(i, j, k));
                                    const Eigen::Index up = phi >= 0.0 ? L : R;
                                    Cq(L, up) -= phi, Cq(R, up) += phi;
                                    Cq(L, R) += c, Cq(L, L) -= c, Cq(R, L) += c, Cq(R, R) -= c;
                                } else if (hasRight) {  // low boundary: the dummy is below
                                    const double w = weight[d][0][std::size_t(a) + std::size_t(n[(d + 1) % 3]) * b][q];
                                    const Eigen::Index R = Eigen::Index(g.cellIndex(i, j, k));
                                    Cq(R, R) += phi * (phi >= 0.0 ? w : 1.0) - c * (1.0 - w);
                                } else {  // high boundary
                                    const double w = weight[d][1][std::size_t(a) + std::size_t(n[(d + 1) % 3]) * b][q];
                                    const Eigen::Index L = Eigen::Index(g.cellIndex(left[0], left[1], left[2]));
                                    Cq(L, L) -= phi * (phi >= 0.0 ? 1.0 : w) + c * (1.0 - w);
                                }
                            }
                        }
            const double dt = 0.05;
            Eigen::VectorXd V(N);
            Eigen::MatrixXd un(N, 3);
            for (Eigen::Index q = 0; q < N; ++q) {
                V[q] = g.volumes()[std::size_t(q)];
                un.row(q) = Eigen::RowVector3d(sample(rng), sample(rng), sample(rng));
            }
            Eigen::MatrixXd explicitStep(N, 3);
            for (int q = 0; q < 3; ++q)
                explicitStep.col(q) = un.col(q) + dt * V.cwiseInverse().asDiagonal() * (C[std::size_t(q)] * un.col(q));
            // The expected step: backward Euler in the end cells, explicit outside.
            std::vector<Eigen::Index> ends, outside;
            for (Eigen::Index q = 0; q < N; ++q) (inEndLayer(int(q % ni), ni, layers) ? ends : outside).push_back(q);
            const Eigen::Index ne = Eigen::Index(ends.size());
            Eigen::MatrixXd expected = explicitStep;
            for (int p = 0; p < 3; ++p) {
                const Eigen::MatrixXd& Cp = C[std::size_t(p)];
                Eigen::MatrixXd M(ne, ne);
                Eigen::VectorXd rhs(ne);
                for (Eigen::Index r = 0; r < ne; ++r) {
                    for (Eigen::Index q = 0; q < ne; ++q) M(r, q) = -dt * Cp(ends[r], ends[q]);
                    M(r, r) += V[ends[r]];
                    rhs[r] = V[ends[r]] * un(ends[r], p);
                    for (const Eigen::Index o : outside) rhs[r] += dt * Cp(ends[r], o) * un(o, p);
                }
                const Eigen::VectorXd backwardEuler = M.fullPivLu().solve(rhs);
                for (Eigen::Index r = 0; r < ne; ++r) expected(ends[r], p) = backwardEuler[r];
            }
            for (Eigen::Index r = 0; r < ne; ++r) {
                double courant = 0.0;
                const std::array<int, 3> c{int(ends[r] % ni), int(ends[r] / ni % nj), int(ends[r] / (ni * nj))};
                for (int d = 0; d < 3; ++d)
                    for (int e = 0; e < 2; ++e) {
                        std::array<int, 3> face = c;
                        face[d] += e;
                        courant += std::abs(flux[d][g.faceIndex(d, face[0], face[1], face[2])]);
                    }
                largestCourant = std::max(largestCourant, dt * courant / (2.0 * V[ends[r]]));
            }

            std::vector<Vec3> u(static_cast<std::size_t>(N)), uOld(static_cast<std::size_t>(N));
            for (Eigen::Index q = 0; q < N; ++q) {
                u[std::size_t(q)] = explicitStep.row(q).transpose();
                uOld[std::size_t(q)] = un.row(q).transpose();
            }
            implicitEndLayerTransport(m, layers, nu, flux, g.volumes(), weight, dt, uOld, u);
            double error = 0.0, scale = 0.0;
            for (Eigen::Index q = 0; q < N; ++q)
                error = std::max(error, (u[std::size_t(q)] - Vec3(expected.row(q).transpose())).norm()),
                scale = std::max(scale, expected.row(q).norm());
            std::printf("end layers %d%s: |delta form - backward Euler| %.3e (of %.3f)\n", layers,
                        periodicJ ? ", periodic j" : "", error, scale);
            worst = std::max(worst, error / scale);
            std::vector<Vec3> steady = uOld;
            implicitEndLayerTransport(m, layers, nu, flux, g.volumes(), weight, dt, uOld, steady);
            double moved = 0.0;
            for (std::size_t q = 0; q < steady.size(); ++q) moved = std::max(moved, (steady[q] - uOld[q]).norm());
            EXPECT_EQ(moved, 0.0);
        }
    std::printf("largest Courant number of an end cell %.3g\n", largestCourant);
    EXPECT_GT(largestCourant, 10.0);
    EXPECT_LT(worst, 1e-12);
}

// The end layers leave the time-step limit: a uniform stream along i through cells of width h
// except the first and last, h / 10, is held at C h / (10 U) by them, at C h / U without them.
TEST(FlowOperators, ImplicitEndLayersLeaveTheTimeStepLimit) {
    const int n = 10;
    const double U = 1.0, C = 0.5, h = 1.0 / n;
    StructuredGrid g(n, 4, 4);
    const auto x = [&](int i) { return i == 0 ? 0.0 : i == n ? (n - 1.8) * h : (i - 0.9) * h; };
    for (int k = 0; k <= 4; ++k)
        for (int j = 0; j <= 4; ++j)
            for (int i = 0; i <= n; ++i) g.node(i, j, k) = Vec3(x(i), j * h, k * h);
    g.computeMetrics();
    for (const int layers : {0, 1}) {
        FlowModel model;
        model.ni = n, model.nj = model.nk = 4;
        model.reynolds = 1e6;
        model.scheme.courantNumber = C;
        model.scheme.implicitEndLayers = layers;
        for (int s = 0; s < 6; ++s) model.patches.push_back(patch(GridSide(s), std::make_shared<Inflow>(Vec3(U, 0, 0))));
        const FlowSolver flow(model);
        const FlowState state = makeFlowState(model, g, [&](const Vec3&) { return Vec3(U, 0, 0); });
        const TimeStepLimit limit = flow.timeStepLimit(state);
        const double expected = layers == 0 ? C * 0.1 * h / U : C * h / U;
        std::printf("end layers %d: time step %.6g at cell (%d, %d, %d), expected %.6g\n", layers, limit.timeStep,
                    limit.cell.i, limit.cell.j, limit.cell.k, expected);
        EXPECT_NEAR(limit.timeStep, expected, 1e-12 * expected);
        EXPECT_FALSE(limit.viscous);
        if (layers > 0) {
            EXPECT_FALSE(inEndLayer(limit.cell.i, n, layers));
        }
    }
}

TEST(FlowOperators, ConvectionSecondOrderOnDistortedGrid) {
    // A finite-volume operator approximates the cell average (1/V) int_V div(u u) dV =
    // (1/V) sum_faces int_face u (u.n) dS (divergence theorem), which is what it is measured
    // against: the surface integrals on the cell's bilinear faces by 3 x 3 Gauss-Legendre points
    // (exact to ~h^6). The operator's own error (midpoint flux quadrature, third-order upwind face
    // values) then converges at 2.04, 2.02 (and 2.01 from 64^3 to 96^3), from above. Compared
    // with the point value at the cell centre instead, the order was 1.84, 1.94 (1.99 from 48^3
    // to 96^3): the O(h^2) difference between a cell's average and its centre value is no error
    // of the operator, and on this grid it partly cancels the operator's leading error, so the
    // higher-order terms of the sum pulled the observed order below 2.
    std::vector<int> ns{16, 32, 64};
    std::vector<double> errors;
    const QuadratureRule gauss = gaussLegendre(3);
    for (int n : ns) {
        const StructuredGrid g = mappedGrid(n, n, n, [](double a, double b, double c) { return distortedUnitCube(a, b, c); });
        const FiniteVolumeMetrics m(g, kNotPeriodic);
        const auto u = exactPadded<Vec3>(m, manufacturedVelocity);
        FaceField F = makeFaceField(g);
        forEachFace(m, [&](int d, int i, int j, int k, bool) {
            F[d][g.faceIndex(d, i, j, k)] = manufacturedVelocity(g.faceCentre(d, i, j, k)).dot(g.faceArea(d, i, j, k));
        });
        FaceVectorField uf = makeFaceVectorField(g);
        upwindFaceValues(m, u, F, 1.0, uf);
        for (int d = 0; d < 3; ++d)
            for (std::size_t f = 0; f < uf[d].size(); ++f) uf[d][f] *= F[d][f];
        std::vector<Vec3> div;
        faceBalance(g, uf, div);
        // int u (u.dS) over face (d; i, j, k), the bilinear patch of its four nodes, along +d.
        auto faceIntegral = [&](int d, const std::array<int, 3>& face) {
            const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
            auto node = [&](int a, int b) {
                std::array<int, 3> q = face;
                q[d1] += a;
                q[d2] += b;
                return g.node(q[0], q[1], q[2]);
            };
            const Vec3 x00 = node(0, 0), x10 = node(1, 0), x01 = node(0, 1), x11 = node(1, 1);
            Vec3 sum = Vec3::Zero();
            for (std::size_t a = 0; a < gauss.node.size(); ++a)
                for (std::size_t b = 0; b < gauss.node.size(); ++b) {
                    const double s = 0.5 * (1.0 + gauss.node[a]), t = 0.5 * (1.0 + gauss.node[b]);
                    const Vec3 x = (1 - s) * (1 - t) * x00 + s * (1 - t) * x10 + (1 - s) * t * x01 + s * t * x11;
                    const Vec3 dS = ((1 - t) * (x10 - x00) + t * (x11 - x01)).cross((1 - s) * (x01 - x00) + s * (x11 - x10));
                    const Vec3 uq = manufacturedVelocity(x);
                    sum += (0.25 * gauss.weight[a] * gauss.weight[b]) * uq * uq.dot(dS);
                }
            return sum;
        };
        double worst = 0.0;
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    if (!inCore(g, i, j, k, 2)) continue;
                    Vec3 outflow = Vec3::Zero();
                    for (int d = 0; d < 3; ++d) {
                        std::array<int, 3> high{i, j, k};
                        high[d] += 1;
                        outflow += faceIntegral(d, high) - faceIntegral(d, {i, j, k});
                    }
                    const std::size_t c = g.cellIndex(i, j, k);
                    worst = std::max(worst, ((div[c] - outflow) / g.volumes()[c]).cwiseAbs().maxCoeff());
                }
        errors.push_back(worst);
    }
    printOrders("convection div(u u), third-order upwind, distorted grid, against the exact cell average "
                "(cells 2 from the boundary)",
                ns, errors, 2.0);
    EXPECT_GE(observedOrder(errors[0], errors[1]), 2.0) << "16 -> 32";
}

TEST(FlowOperators, DiffusionSecondOrderOnDistortedGrid) {
    std::vector<int> ns{12, 24, 48};
    std::vector<double> errors;
    const double nu = 0.7;
    for (int n : ns) {
        const StructuredGrid g = mappedGrid(n, n, n, [](double a, double b, double c) { return distortedUnitCube(a, b, c); });
        const FiniteVolumeMetrics m(g, kNotPeriodic);
        const auto u = exactPadded<Vec3>(m, manufacturedVelocity);
        FaceField nuF = makeFaceField(g);
        for (auto& v : nuF) std::fill(v.begin(), v.end(), nu);
        FaceVectorField q = makeFaceVectorField(g);
        viscousFluxes(m, u, nuF, nullptr, q);
        std::vector<Vec3> div;
        faceBalance(g, q, div);
        double worst = 0.0;
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    if (!inCore(g, i, j, k, 1)) continue;
                    const Vec3& x = g.centre(i, j, k);
                    // Laplacian by central differences of the exact Jacobian.
                    Vec3 lap = Vec3::Zero();
                    const double h = 1e-3;
                    for (int a = 0; a < 3; ++a) {
                        Vec3 e = Vec3::Zero();
                        e[a] = h;
                        lap += (jacobianOf(manufacturedVelocity, x + e).col(a) - jacobianOf(manufacturedVelocity, x - e).col(a)) /
                               (2 * h);
                    }
                    const std::size_t c = g.cellIndex(i, j, k);
                    worst = std::max(worst, (div[c] / g.volumes()[c] - nu * lap).cwiseAbs().maxCoeff());
                }
        errors.push_back(worst);
    }
    printOrders("diffusion nu lap(u), distorted grid (cells 1 from the boundary)", ns, errors, 1.8);
}

TEST(FlowOperators, PressureGradientSecondOrderOnDistortedGrid) {
    std::vector<int> ns{12, 24, 48};
    std::vector<double> errors;
    for (int n : ns) {
        const StructuredGrid g = mappedGrid(n, n, n, [](double a, double b, double c) { return distortedUnitCube(a, b, c); });
        const FiniteVolumeMetrics m(g, kNotPeriodic);
        const auto p = exactPadded<double>(m, manufacturedPressure);
        std::vector<Vec3> grad;
        cellGradient(m, p, grad);
        double worst = 0.0;
        for (std::size_t c = 0; c < g.cellCount(); ++c) {
            const Vec3& x = g.centres()[c];
            const Vec3 exact = jacobianOf([](const Vec3& y) { return Vec3::Constant(manufacturedPressure(y)); }, x).row(0);
            worst = std::max(worst, (grad[c] - exact).cwiseAbs().maxCoeff());
        }
        errors.push_back(worst);
    }
    printOrders("pressure gradient grad(P), distorted grid (all cells)", ns, errors, 1.8);
}

TEST(FlowOperators, PressureEquationSecondOrderWithDirichletAndNeumannSides) {
    std::vector<int> ns{8, 16, 32};
    std::vector<double> errors;
    std::vector<int> iterations;
    auto gradP = [](const Vec3& x) -> Vec3 {
        return jacobianOf([](const Vec3& y) { return Vec3::Constant(manufacturedPressure(y)); }, x).row(0);
    };
    for (int n : ns) {
        const StructuredGrid g = mappedGrid(n, n, n, [](double a, double b, double c) { return distortedUnitCube(a, b, c); });
        const FiniteVolumeMetrics m(g, kNotPeriodic);
        const auto& L = m.layout();
        // i sides Dirichlet (P_g = 2 P_b - P_1), j and k sides Neumann (fixed flux grad P . S).
        auto faceAt = [&](int d, int s, int a, int b) {
            const auto f = boundaryFaceIndex(L, d, s, a, b);
            return std::pair<Vec3, Vec3>(g.faceCentre(d, f[0], f[1], f[2]),
                                         (s == 0 ? -1.0 : 1.0) * g.faceArea(d, f[0], f[1], f[2]));
        };
        const PressureGhostMaps maps = buildGhostMaps<double, double>(
            L, kNotPeriodic,
            [&](int d, int s, const std::array<int, 3>& cell, int a, int b, GhostLink<double, double>& link) {
                const auto [xf, S] = faceAt(d, s, a, b);
                const Vec3 nrm = S.normalized();
                if (d == 0) {
                    addPressureGhostTerms(m, d, s, cell, -1.0, 2.0 * manufacturedPressure(xf), nrm, link);
                    return;
                }
                std::array<int, 3> ghost = cell;
                ghost[d] += s == 0 ? -1 : 1;
                const double dist = (m.paddedCentres()[L(ghost)] - m.paddedCentres()[L(cell)]).dot(nrm);
                addPressureGhostTerms(m, d, s, cell, 1.0, gradP(xf).dot(nrm) * dist, nrm, link);
            },
            [](int, int, int, int) { return 0.0; });
        std::array<std::vector<char>, 3> mask;
        for (int d = 0; d < 3; ++d) mask[d].assign(g.faceCount(d), 1);
        std::vector<double> source(g.cellCount());
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const Vec3& x = g.centre(i, j, k);
                    double lap = 0.0;
                    const double h = 1e-3;
                    for (int a = 0; a < 3; ++a) {
                        Vec3 e = Vec3::Zero();
                        e[a] = h;
                        lap += (gradP(x + e)[a] - gradP(x - e)[a]) / (2 * h);
                    }
                    source[g.cellIndex(i, j, k)] = g.volume(i, j, k) * lap;
                }
        for (int d = 1; d < 3; ++d)
            for (int s = 0; s < 2; ++s)
                for (int b = 0; b < n; ++b)
                    for (int a = 0; a < n; ++a) {
                        const auto f = boundaryFaceIndex(L, d, s, a, b);
                        mask[d][g.faceIndex(d, f[0], f[1], f[2])] = 0;
                        const auto [xf, S] = faceAt(d, s, a, b);
                        std::array<int, 3> cell = f;
                        if (s == 1) cell[d] -= 1;
                        source[g.cellIndex(cell[0], cell[1], cell[2])] -= gradP(xf).dot(S);
                    }
        const PressureEquation eq(m, maps, mask, false);
        HyprePressureSolver solver(1e-12, 200);
        solver.setMatrix(eq.matrix(), eq.symmetric());
        std::vector<double> p(L.count(), 0.0);
        const auto report = eq.solve(source, maps, solver, p);
        EXPECT_TRUE(report.converged);
        iterations.push_back(report.iterations);
        double worst = 0.0;
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    worst = std::max(worst, std::abs(p[L(i, j, k)] - manufacturedPressure(g.centre(i, j, k))));
        errors.push_back(worst);
        std::printf("  pressure equation N=%d: %s, symmetric %d, %d iterations, residual %.2e\n", n, solver.name(),
                    int(eq.symmetric()), report.iterations, report.relativeResidual);
    }
    printOrders("pressure equation lap(P) = f, Dirichlet i-sides, Neumann j/k-sides, distorted grid", ns, errors, 1.8);
    // O(N) cost: BoomerAMG iteration counts stay flat as N grows 64-fold.
    EXPECT_LE(iterations.back(), iterations.front() + 6);
}

TEST(FlowOperators, CompactPressureOperatorHasNoCheckerboardNullSpace) {
    // A checkerboard P = (-1)^(i+j+k) is invisible to a wide (centred) gradient; the compact
    // face gradient of the pressure equation must see it at full strength.
    const int n = 12;
    const StructuredGrid g = mappedGrid(n, n, n, [](double a, double b, double c) { return distortedUnitCube(a, b, c); });
    const FiniteVolumeMetrics m(g, {true, true, true});
    const PressureGhostMaps maps = buildGhostMaps<double, double>(
        m.layout(), {true, true, true}, [&](int, int, const std::array<int, 3>& cell, int, int, GhostLink<double, double>& link) { link.add(m.layout()(cell), 1.0); },
        [](int, int, int, int) { return 0.0; });
    std::array<std::vector<char>, 3> mask;
    for (int d = 0; d < 3; ++d) mask[d].assign(g.faceCount(d), 1);
    const PressureEquation eq(m, maps, mask, false);
    Eigen::VectorXd chess(Eigen::Index(g.cellCount())), smooth(Eigen::Index(g.cellCount()));
    std::vector<double> chessPadded(m.layout().count(), 0.0);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                chess[Eigen::Index(g.cellIndex(i, j, k))] = ((i + j + k) % 2 == 0) ? 1.0 : -1.0;
                chessPadded[m.layout()(i, j, k)] = chess[Eigen::Index(g.cellIndex(i, j, k))];
                smooth[Eigen::Index(g.cellIndex(i, j, k))] = std::sin(2 * kPi * i / n);
            }
    maps.apply(chessPadded);
    std::vector<Vec3> wide;
    cellGradient(m, chessPadded, wide);
    double wideMax = 0.0;
    for (const Vec3& v : wide) wideMax = std::max(wideMax, v.norm());
    const double compact = (eq.matrix() * chess).norm() / chess.norm();
    const double smoothRatio = (eq.matrix() * smooth).norm() / smooth.norm();
    std::printf("checkerboard: |A chess|/|chess| = %.3f (smooth mode %.4f), max |wide grad(chess)| = %.2e\n", compact,
                smoothRatio, wideMax);
    double rowSum = 0.0;  // |A|_inf, the largest amplification any mode can get
    for (int r = 0; r < eq.matrix().outerSize(); ++r) {
        double sum = 0.0;
        for (SparseRowMatrix::InnerIterator it(eq.matrix(), r); it; ++it) sum += std::abs(it.value());
        rowSum = std::max(rowSum, sum);
    }
    std::printf("  |A|_inf = %.3f: the checkerboard gets %.0f%% of it\n", rowSum, 100.0 * compact / rowSum);
    EXPECT_GT(compact, 20.0 * smoothRatio);
    EXPECT_GT(compact, 0.25 * rowSum);
}

TEST(FlowOperators, ProjectionLeavesDivergenceBelowSolverTolerance) {
    const int n = 12;
    FlowModel model;
    model.ni = model.nj = model.nk = n;
    model.reynolds = 50.0;
    model.scheme.pressureTolerance = 1e-10;
    for (int s = 0; s < 6; ++s) model.patches.push_back(patch(GridSide(s), std::make_shared<NoSlipWall>()));
    model.patches[3] = patch(GridSide::jMax, std::make_shared<PrescribedPressure>(0.0));
    FlowSolver solver(model);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    FlowState state = makeFlowState(model, mappedGrid(n, n, n, [](double a, double b, double c) { return distortedUnitCube(a, b, c); }),
                                    [](const Vec3& x) { return manufacturedVelocity(x); });
    for (Vec3& u : state.velocity) u += 0.3 * Vec3(uni(rng), uni(rng), uni(rng));
    for (int step = 0; step < 3; ++step) {
        const StepReport r = solver.step(state, 0.01);
        std::printf("projection step %d: max div F* = %.3e -> max div F = %.3e (%d iterations, residual %.2e)\n", step,
                    r.predictedDivergence, r.maxDivergence, r.pressure.iterations, r.pressure.relativeResidual);
        EXPECT_TRUE(r.pressure.converged);
        EXPECT_LT(r.maxDivergence, 20.0 * model.scheme.pressureTolerance * r.predictedDivergence);
        const auto div = solver.divergence(state);
        double worst = 0.0;
        for (double d : div) worst = std::max(worst, std::abs(d));
        EXPECT_NEAR(worst, r.maxDivergence, 1e-15);
    }
}
