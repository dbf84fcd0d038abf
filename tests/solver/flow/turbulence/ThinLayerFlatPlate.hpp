#pragma once
// The flat plate, turbulent from the leading edge, by the thin-layer (boundary-layer) equations
//   u du/dx + v du/dy = d/dy[(1/Re + nu_t) du/dy],  du/dx + dv/dy = 0,
// marched implicitly in x from x = 1e-5 L, with nu_t from baldwinLomax() and the friction velocity
// from frictionVelocity() at every station, as the flow solver calls them: the Baldwin-Lomax
// plate's grid-converged C_F in a fraction of a second, for test_flat_plate_boundary_layer and as
// the reference of the coupled flow-solver plate (test_turbulent_flat_plate).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/flow/turbulence/EddyViscosity.hpp"

namespace sailtank::flowtest {

struct FlatPlateResult {
    double dragCoefficient = 0.0;    // 2 theta at x = L
    double integratedFriction = 0.0;  // int_0^L c_f dx
    double firstCellYPlus = 0.0;      // at x = L
    double worstColesFernholz = 0.0;  // largest |c_f / c_f,Coles-Fernholz - 1| at Re_theta >= 2000
};

inline double momentumThickness(const std::vector<double>& y, const std::vector<double>& u) {
    double theta = 0.0;
    for (std::size_t j = 1; j < y.size(); ++j)
        theta += 0.5 * (u[j] * (1 - u[j]) + u[j - 1] * (1 - u[j - 1])) * (y[j] - y[j - 1]);
    return theta;
}

inline double colesFernholz(double reTheta) { return 2.0 / std::pow(std::log(reTheta) / 0.384 + 4.127, 2); }

// Thomas algorithm: a[j] u[j-1] + b[j] u[j] + c[j] u[j+1] = d[j], j = 1..n-2; u[0], u[n-1] given.
inline void solveTridiagonal(const std::vector<double>& a, std::vector<double> b, const std::vector<double>& c,
                      std::vector<double> d, std::vector<double>& u) {
    const std::size_t n = u.size();
    d[1] -= a[1] * u[0];
    d[n - 2] -= c[n - 2] * u[n - 1];
    for (std::size_t j = 2; j + 1 < n; ++j) {
        const double w = a[j] / b[j - 1];
        b[j] -= w * c[j - 1];
        d[j] -= w * d[j - 1];
    }
    u[n - 2] = d[n - 2] / b[n - 2];
    for (std::size_t j = n - 3; j >= 1; --j) u[j] = (d[j] - c[j] * u[j + 1]) / b[j];
}

inline FlatPlateResult marchFlatPlate(double re, bool print, double growth = 1.04, int steps = 3000) {
    // Wall-normal nodes: first spacing y+ ~ 0.5 at the trailing edge, growing by `growth`, to 4 delta(L).
    const double height = 4.0 * 0.37 * std::pow(re, -0.2);
    std::vector<double> y{0.0};
    for (double h = 0.5 / (0.04 * re); y.back() < height; h *= growth) y.push_back(y.back() + h);
    const std::size_t n = y.size();
    std::vector<double> u(n, 1.0), v(n, 0.0), nuT(n, 0.0);
    u[0] = 0.0;
    const turbulence::BaldwinLomaxConstants blc;
    std::vector<double> yIn(y.begin() + 1, y.end() - 1), vort(n - 2), speed(n - 2), nuIn(n - 2);

    // Stations: geometric in x from x0 = 1e-5 to 1.
    const double x0 = 1e-5, ratio = std::pow(1.0 / x0, 1.0 / steps);
    double x = x0, cfPrev = 0.0, xPrev = 0.0, integral = 0.0, worstColes = 0.0;
    std::vector<double> a(n), b(n), c(n), d(n), uOld(n);
    if (print) std::printf("      Re_x      c_f      Re_theta   Coles-Fernholz  y1+\n");
    for (int s = 1; s <= steps; ++s) {
        const double xn = x0 * std::pow(ratio, s), dx = xn - x;
        uOld = u;
        const std::vector<double> vOld = v;
        for (int picard = 0; picard < 2; ++picard) {
            // Lagged coefficients: mean of the old and current iterate.
            for (std::size_t j = 1; j + 1 < n; ++j) {
                const double uc = 0.5 * (uOld[j] + u[j]), vc = 0.5 * (vOld[j] + v[j]);
                const double hm = y[j] - y[j - 1], hp = y[j + 1] - y[j], hc = 0.5 * (hm + hp);
                const double nuM = 1.0 / re + 0.5 * (nuT[j] + nuT[j - 1]);
                const double nuP = 1.0 / re + 0.5 * (nuT[j] + nuT[j + 1]);
                a[j] = -vc / (hm + hp) - nuM / (hm * hc);
                c[j] = vc / (hm + hp) - nuP / (hp * hc);
                b[j] = uc / dx + nuM / (hm * hc) + nuP / (hp * hc);
                d[j] = uc / dx * uOld[j];
            }
            solveTridiagonal(a, b, c, d, u);
            for (std::size_t j = 1; j < n; ++j)
                v[j] = v[j - 1] - (y[j] - y[j - 1]) * 0.5 * ((u[j] - uOld[j]) + (u[j - 1] - uOld[j - 1])) / dx;
            // Baldwin-Lomax on the wall-normal line of nodes, as on a grid line of cells.
            for (std::size_t j = 1; j + 1 < n; ++j) {
                vort[j - 1] = std::abs(u[j + 1] - u[j - 1]) / (y[j + 1] - y[j - 1]);
                speed[j - 1] = u[j];
            }
            const double uTau = turbulence::frictionVelocity(u[1], y[1], re);
            turbulence::baldwinLomax(yIn, vort, speed, uTau, re, blc, nuIn);
            for (std::size_t j = 1; j + 1 < n; ++j) nuT[j] = nuIn[j - 1];
        }
        x = xn;
        const double cf = 2.0 / re * u[1] / y[1];
        integral += 0.5 * (cf + cfPrev) * (x - xPrev);
        cfPrev = cf;
        xPrev = x;
        const double reTheta = momentumThickness(y, u) * re, cfColes = colesFernholz(reTheta);
        if (reTheta >= 2000.0) worstColes = std::max(worstColes, std::abs(cf / cfColes - 1.0));
        if (print && s % (steps / 10) == 0)
            std::printf("%10.3e  %.4e  %8.0f   %.4e      %.2f\n", re * x, cf, reTheta, cfColes,
                        y[1] * std::sqrt(cf / 2) * re);
    }
    FlatPlateResult r;
    r.dragCoefficient = 2.0 * momentumThickness(y, u);
    r.integratedFriction = integral;
    r.firstCellYPlus = y[1] * std::sqrt(cfPrev / 2) * re;
    r.worstColesFernholz = worstColes;
    return r;
}

}  // namespace sailtank::flowtest
