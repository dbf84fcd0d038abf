#include "solver/flow/turbulence/BaldwinLomax.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/flow/turbulence/WallLaw.hpp"

namespace sailtank::turbulence {

namespace {

// Vertex of the parabola through three samples of F around its discrete maximum, so that y_max
// and F_max do not jump from cell to cell as the profile moves through the grid.
void refinePeak(double y0, double f0, double y1, double f1, double y2, double f2, double& yPeak,
                double& fPeak) {
    const double d01 = (f1 - f0) / (y1 - y0), d12 = (f2 - f1) / (y2 - y1);
    const double curvature = (d12 - d01) / (y2 - y0);  // half the second derivative
    if (!(curvature < 0.0)) return;
    const double slopeAtY1 = d01 + curvature * (y1 - y0);  // Newton form, derivative at y1
    const double shift = -slopeAtY1 / (2.0 * curvature);
    const double yv = y1 + shift;
    if (yv <= y0 || yv >= y2) return;
    yPeak = yv;
    fPeak = f1 + slopeAtY1 * shift + curvature * shift * shift;
}

}  // namespace

BaldwinLomaxScales baldwinLomax(std::span<const double> y, std::span<const double> vorticity,
                                std::span<const double> speed, double uTau, double reynolds,
                                const BaldwinLomaxConstants& c, std::span<double> nuT) {
    const std::size_t n = y.size();
    if (vorticity.size() != n || speed.size() != n || nuT.size() != n)
        throw std::invalid_argument("baldwinLomax: the line has " + std::to_string(n) +
                                    " wall distances but " + std::to_string(vorticity.size()) +
                                    " vorticities, " + std::to_string(speed.size()) +
                                    " speeds and " + std::to_string(nuT.size()) + " outputs");
    BaldwinLomaxScales s;
    s.crossover = n;
    if (n == 0) return s;

    // F(y) of every sample, kept in nuT until nu_t overwrites it: the inner value follows from it
    // as l^2 |omega| = (kappa F)^2 / |omega|, so the damping is evaluated once per sample.
    for (std::size_t m = 0; m < n; ++m)
        nuT[m] = y[m] * vorticity[m] * vanDriestDamping(yPlus(y[m], uTau, reynolds), c.aPlus);

    std::size_t peak = 0;
    for (std::size_t m = 0; m < n; ++m) {
        if (nuT[m] > s.fMax) {
            s.fMax = nuT[m];
            peak = m;
        } else if (nuT[m] < c.peakCutoff * s.fMax) {
            break;
        }
    }
    s.yMax = y[peak];
    if (peak > 0 && peak + 1 < n)
        refinePeak(y[peak - 1], nuT[peak - 1], y[peak], s.fMax, y[peak + 1], nuT[peak + 1], s.yMax, s.fMax);
    for (double u : speed) s.uDif = std::max(s.uDif, u);
    if (!(s.fMax > 0.0)) {  // no shear on the line: no eddy viscosity
        std::fill(nuT.begin(), nuT.end(), 0.0);
        return s;
    }
    s.fWake = std::min(s.yMax * s.fMax, c.cWk * s.yMax * s.uDif * s.uDif / s.fMax);

    const double outerScale = c.k * c.cCp * s.fWake;
    for (std::size_t m = 0; m < n; ++m) {
        const double r = c.cKleb * y[m] / s.yMax, r2 = r * r;
        const double nuOuter = outerScale / (1.0 + 5.5 * r2 * r2 * r2);
        if (s.crossover == n) {
            const double kf = c.kappa * nuT[m];
            const double nuInner = vorticity[m] > 0.0 ? kf * kf / vorticity[m] : 0.0;
            if (nuInner < nuOuter) {
                nuT[m] = nuInner;
                continue;
            }
            s.crossover = m;
        }
        nuT[m] = nuOuter;
    }
    return s;
}

double vorticityMagnitude(const Mat3& g) {
    return Vec3(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1)).norm();
}

}  // namespace sailtank::turbulence
