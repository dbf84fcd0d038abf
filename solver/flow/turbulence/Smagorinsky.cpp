#include "solver/flow/turbulence/Smagorinsky.hpp"

#include <cmath>

#include "solver/flow/turbulence/WallLaw.hpp"

namespace sailtank::turbulence {

double strainRateMagnitude(const Mat3& g) {
    const Mat3 s = 0.5 * (g + g.transpose());
    return std::sqrt(2.0 * s.cwiseProduct(s).sum());
}

double smagorinskyViscosity(double delta, double strainRate, double yp, const SmagorinskyConstants& c) {
    const double l = c.cs * delta * vanDriestDamping(yp, c.aPlus);
    return l * l * strainRate;
}

}  // namespace sailtank::turbulence
