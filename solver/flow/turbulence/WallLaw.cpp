#include "solver/flow/turbulence/WallLaw.hpp"

#include <algorithm>
#include <cmath>

namespace sailtank::turbulence {

namespace {

// Root of an increasing function f on [0, hi] with f(0) <= 0 <= f(hi): Newton steps, falling
// back to bisection whenever a step leaves the bracket or the function overflows (exp of a large
// u+ in Spalding's law).
template <class F, class DF>
double increasingRoot(F f, DF df, double hi, double guess) {
    double lo = 0.0;
    double x = guess;
    for (int it = 0; it < 200; ++it) {
        const double fx = f(x);
        if (fx == 0.0) return x;
        if (!std::isfinite(fx) || fx > 0.0) hi = x;
        else lo = x;
        double next = x - fx / df(x);
        if (!std::isfinite(next) || next <= lo || next >= hi) next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 1e-14 * std::max(1.0, std::abs(x))) return next;
        x = next;
    }
    return x;
}

}  // namespace

double SpaldingLaw::yPlus(double u) const {
    const double ku = kappa * u;
    return u + std::exp(-kappa * b) * (std::exp(ku) - 1.0 - ku - 0.5 * ku * ku - ku * ku * ku / 6.0);
}

double SpaldingLaw::dyPlusDuPlus(double u) const {
    const double ku = kappa * u;
    return 1.0 + std::exp(-kappa * b) * kappa * (std::exp(ku) - 1.0 - ku - 0.5 * ku * ku);
}

double SpaldingLaw::uPlus(double yp) const {
    if (yp <= 0.0) return 0.0;
    // y+(u) >= u, so the root lies in [0, y+]; the log law is a close first guess past the buffer.
    const double guess = yp > 11.0 ? std::min(yp, std::log(yp) / kappa + b) : yp;
    return increasingRoot([&](double u) { return yPlus(u) - yp; },
                          [&](double u) { return dyPlusDuPlus(u); }, yp, guess);
}

double frictionVelocityFromShear(double tauWall) { return std::sqrt(std::abs(tauWall)); }

double frictionVelocity(double tangentialSpeed, double wallDistance, double reynolds,
                        const SpaldingLaw& law) {
    // With R = U_1 y_1 Re = u+ y+, u+ solves u+ y+(u+) = R. Since y+(u) >= u, u+ <= sqrt(R).
    const double r = std::abs(tangentialSpeed) * wallDistance * reynolds;
    if (!(r > 0.0)) return 0.0;
    const double hi = std::sqrt(r);
    const double uPlus =
        increasingRoot([&](double u) { return u * law.yPlus(u) - r; },
                       [&](double u) { return law.yPlus(u) + u * law.dyPlusDuPlus(u); }, hi, hi);
    return std::abs(tangentialSpeed) / uPlus;
}

double vanDriestDamping(double yp, double aPlus) { return 1.0 - std::exp(-yp / aPlus); }

}  // namespace sailtank::turbulence
