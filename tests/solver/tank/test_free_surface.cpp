// Kinematic free-surface condition (Eq. 9) on a curvilinear, moving sheet of nodes: a manufactured
// height field h(x, y, t) with an arbitrary fluid and node velocity. The discrete rate must converge
// to the exact dh/dt following the node at second order in the sheet spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/tank/FreeSurface.hpp"

using namespace sailtank;

namespace {

constexpr double A = 0.01, k = 2.0 * kPi, l = kPi, omega = 3.0;
double h(double x, double y, double t) { return A * std::sin(k * x - omega * t) * std::cos(l * y); }
double hx(double x, double y, double t) { return A * k * std::cos(k * x - omega * t) * std::cos(l * y); }
double hy(double x, double y, double t) { return -A * l * std::sin(k * x - omega * t) * std::sin(l * y); }
double ht(double x, double y, double t) { return -A * omega * std::cos(k * x - omega * t) * std::cos(l * y); }

// A polar-like sheet (a: angle, b: radius), distorted, like the O-O grid's free-surface faces.
FreeSurfaceSheet sheet(int n, double t) {
    FreeSurfaceSheet s(2 * n, n);
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a <= s.na; ++a) {
            const double angle = kPi * a / s.na, radius = 0.3 + 0.7 * b / s.nb;
            const double wobble = 0.05 * std::sin(3.0 * angle) * radius;
            const std::size_t i = s.index(a, b);
            s.x[i] = (radius + wobble) * std::cos(angle);
            s.y[i] = (radius - wobble) * std::sin(angle) + 0.1;
            s.h[i] = h(s.x[i], s.y[i], t);
        }
    return s;
}

}  // namespace

TEST(FreeSurface, KinematicRateConvergesAtSecondOrder) {
    const double t = 0.37;
    std::printf("%6s %14s %8s\n", "N", "max error", "order");
    double previous = 0.0;
    double order = 0.0;
    for (int n : {8, 16, 32, 64}) {
        FreeSurfaceSheet s = sheet(n, t);
        std::vector<Vec3> u(s.nodeCount()), v(s.nodeCount());
        std::vector<double> exact(s.nodeCount());
        for (std::size_t i = 0; i < s.nodeCount(); ++i) {
            const double x = s.x[i], y = s.y[i];
            const Vec3 fluid(0.3 * std::cos(y), -0.2 + 0.1 * x, 0.0);
            v[i] = Vec3(0.5 * y, 0.2 * x, 0.0);
            // Choose u3 so that h is an exact solution of Eq. 9 in the ground frame:
            // h_t + u1 h_x + u2 h_y = u3.
            u[i] = fluid;
            u[i].z() = ht(x, y, t) + fluid.x() * hx(x, y, t) + fluid.y() * hy(x, y, t);
            // The node-following rate is then h_t + v . grad h.
            exact[i] = ht(x, y, t) + v[i].x() * hx(x, y, t) + v[i].y() * hy(x, y, t);
        }
        const auto rate = kinematicRate(s, u, v);
        double err = 0.0;
        for (std::size_t i = 0; i < rate.size(); ++i) err = std::max(err, std::abs(rate[i] - exact[i]));
        if (previous > 0.0) order = std::log2(previous / err);
        std::printf("%6d %14.6e %8.3f\n", n, err, previous > 0.0 ? order : 0.0);
        previous = err;
    }
    EXPECT_GT(order, 1.8);
}

TEST(FreeSurface, DampingZoneDecaysHeightAtItsRate) {
    FreeSurfaceSheet s = sheet(8, 0.0);
    for (auto& z : s.h) z = 0.01;  // flat raised surface: the kinematic rate vanishes with u = v = 0
    WaveDampingZone zone;
    zone.innerRadius = 0.5;
    zone.outerRadius = 1.0;
    zone.strength = 2.0;
    const std::vector<Vec3> zero(s.nodeCount(), Vec3::Zero());
    const double dt = 1e-3;
    for (int step = 0; step < 100; ++step) advanceFreeSurface(s, zero, zero, zone, dt);
    double worst = 0.0;
    for (std::size_t i = 0; i < s.nodeCount(); ++i) {
        const double mu = zone.coefficient(s.x[i], s.y[i]);
        const double expected = 0.01 * std::pow(1.0 - mu * dt, 100);
        worst = std::max(worst, std::abs(s.h[i] - expected));
        if (std::hypot(s.x[i], s.y[i]) < zone.innerRadius) {
            EXPECT_DOUBLE_EQ(s.h[i], 0.01);  // untouched inside the zone's inner radius
        }
    }
    std::printf("damping: worst deviation from (1 - mu dt)^n decay %.3e\n", worst);
    EXPECT_LT(worst, 1e-15);
}

TEST(FreeSurface, SheetLevelIntegratesAreaAndHeightAtSecondOrder) {
    // A half annulus 0.3 < r < 1, y > 0, with h = 1 + 2 y: area pi (1 - 0.3^2) / 2 and
    // integral of h the area plus 2 * 2 (1 - 0.3^3) / 3. The cells are chords of the circles, so
    // both converge at second order in the spacing.
    const double area = 0.5 * kPi * (1.0 - 0.09), volume = area + 4.0 * (1.0 - 0.027) / 3.0;
    double previousArea = 0.0, previousVolume = 0.0, orderArea = 0.0, orderVolume = 0.0;
    for (int n : {8, 16, 32}) {
        FreeSurfaceSheet s(2 * n, n);
        for (int b = 0; b <= s.nb; ++b)
            for (int a = 0; a <= s.na; ++a) {
                const double angle = kPi * a / s.na, radius = 0.3 + 0.7 * b / s.nb;
                const std::size_t i = s.index(a, b);
                s.x[i] = radius * std::cos(angle);
                s.y[i] = radius * std::sin(angle);
                s.h[i] = 1.0 + 2.0 * s.y[i];
            }
        const SheetLevel level = sheetLevel(s);
        const double eArea = std::abs(level.area - area), eVolume = std::abs(level.volume - volume);
        if (previousArea > 0.0) {
            orderArea = std::log2(previousArea / eArea);
            orderVolume = std::log2(previousVolume / eVolume);
        }
        std::printf("n %2d: area %.8f (exact %.8f, error %.2e), integral of h %.8f (exact %.8f, error %.2e), "
                    "orders %.2f / %.2f\n", n, level.area, area, eArea, level.volume, volume, eVolume, orderArea,
                    orderVolume);
        previousArea = eArea;
        previousVolume = eVolume;
    }
    EXPECT_GT(orderArea, 1.9);
    EXPECT_GT(orderVolume, 1.9);
    EXPECT_LT(previousVolume, 2e-3 * volume);
}

// The local step of the columns at the sheet's ends (the pole lines of the O-O grid): at a step
// ten times the sheet's explicit limit, those nodes move by dt / (1 + dt lambda / C) times their
// rate, which keeps their Courant number under C; every other node by dt times its rate, as
// without local columns; and the sheet's Courant number leaves those columns out.
TEST(FreeSurface, LocalColumnsAdvanceAtTheirOwnCourantLimit) {
    const FreeSurfaceSheet s0 = sheet(16, 0.2);
    std::vector<Vec3> u(s0.nodeCount()), v(s0.nodeCount(), Vec3::Zero());
    for (std::size_t n = 0; n < u.size(); ++n) u[n] = Vec3(1.5 + s0.y[n], 0.5 - s0.x[n], 0.1 * s0.x[n]);
    const WaveDampingZone none;
    const double C = 0.5;
    const SurfaceCourant all = surfaceCourant(s0, u, v, 1.0);
    const double dt = 10.0 * C / all.courant;
    const std::vector<double> rate = kinematicRate(s0, u, v);
    const std::vector<double> perUnitTime = surfaceCourantNumbers(s0, u, v, 1.0);
    FreeSurfaceSheet plain = s0, local = s0;
    advanceFreeSurface(plain, u, v, none, dt);
    advanceFreeSurface(local, u, v, none, dt, {}, 1, C);
    double worstLocal = 0.0, worstOther = 0.0, largestCourant = 0.0;
    for (int b = 0; b <= s0.nb; ++b)
        for (int a = 0; a <= s0.na; ++a) {
            const std::size_t n = s0.index(a, b);
            if (b == 0 || b == s0.nb) {
                const double step = dt / (1.0 + dt * perUnitTime[n] / C);
                worstLocal = std::max(worstLocal, std::abs(local.h[n] - s0.h[n] - step * rate[n]));
                largestCourant = std::max(largestCourant, step * perUnitTime[n]);
            } else {
                worstOther = std::max(worstOther, std::abs(local.h[n] - plain.h[n]));
            }
        }
    const SurfaceCourant inner = surfaceCourant(s0, u, v, 1.0, {}, 1);
    std::printf("dt = %.3g (10 x the sheet's limit): end columns off their local step by %.2e, largest Courant %.3f "
                "(C = %.2f); other nodes off the plain step by %.2e; sheet Courant per unit time %.3f at b = %d, "
                "without the end columns %.3f at b = %d\n",
                dt, worstLocal, largestCourant, C, worstOther, all.courant, all.b, inner.courant, inner.b);
    EXPECT_LT(worstLocal, 1e-15);
    EXPECT_LT(largestCourant, C);
    EXPECT_EQ(worstOther, 0.0);
    EXPECT_GT(inner.b, 0);
    EXPECT_LT(inner.b, s0.nb);
    EXPECT_LE(inner.courant, all.courant);
}
