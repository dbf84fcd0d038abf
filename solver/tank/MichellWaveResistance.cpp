#include "solver/tank/MichellWaveResistance.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "solver/core/Attitude.hpp"
#include "solver/core/GaussLegendre.hpp"

namespace sailtank {

namespace {

// Int_1^inf F(lambda) lambda^2 / sqrt(lambda^2 - 1) dlambda with lambda = cosh t, which removes
// the inverse-square-root singularity at lambda = 1 (dlambda / sqrt(lambda^2 - 1) = dt).
template <class F>
double waveAngleIntegral(F&& amplitudeSquared, const MichellOptions& o) {
    const QuadratureRule t = compositeGaussLegendre(0.0, std::acosh(o.lambdaMax), o.lambdaPanels, 8);
    double sum = 0.0;
    for (std::size_t n = 0; n < t.node.size(); ++n) {
        const double lambda = std::cosh(t.node[n]);
        sum += t.weight[n] * amplitudeSquared(lambda) * lambda * lambda;
    }
    return sum;
}

double michellPrefactor(double speed, double rho, double g) {
    return 4.0 * rho * g * g / (kPi * speed * speed);
}

}  // namespace

double michellWaveResistance(const ThinShip& hull, double speed, double rho,
                             const MichellOptions& o) {
    if (speed <= 0.0) throw std::invalid_argument("michellWaveResistance: speed must be > 0");
    const double k0 = o.gravity / (speed * speed);
    const QuadratureRule along = compositeGaussLegendre(hull.xAft, hull.xFore, o.xPanels, 8);
    const QuadratureRule down = compositeGaussLegendre(-hull.draft, 0.0, o.zPanels, 8);
    const std::vector<double>&xs = along.node, &wx = along.weight, &zs = down.node, &wz = down.weight;
    std::vector<double> f(xs.size() * zs.size());
    for (std::size_t a = 0; a < zs.size(); ++a)
        for (std::size_t b = 0; b < xs.size(); ++b) f[a * xs.size() + b] = hull.halfBreadth(xs[b], zs[a]);

    const auto amplitudeSquared = [&](double lambda) {
        std::complex<double> sum = 0.0;
        for (std::size_t a = 0; a < zs.size(); ++a) {
            const double depthFactor = wz[a] * std::exp(k0 * lambda * lambda * zs[a]);
            std::complex<double> line = 0.0;
            for (std::size_t b = 0; b < xs.size(); ++b)
                line += wx[b] * f[a * xs.size() + b] * std::polar(1.0, k0 * lambda * xs[b]);
            sum += depthFactor * line;
        }
        return std::norm(sum) * (k0 * lambda) * (k0 * lambda);  // |A|^2 after integration by parts
    };
    return michellPrefactor(speed, rho, o.gravity) * waveAngleIntegral(amplitudeSquared, o);
}

double michellWaveResistanceWigley(double L, double B, double T, double speed, double rho,
                                   const MichellOptions& o) {
    const double k0 = o.gravity / (speed * speed);
    const double h = 0.5 * L;
    const auto amplitudeSquared = [&](double lambda) {
        const double a = k0 * lambda;           // wavenumber along x
        const double b = k0 * lambda * lambda;  // decay rate with depth
        // Int_{-h}^{h} (1 - x^2/h^2) e^{iax} dx (real: the integrand's odd part vanishes)
        const double xIntegral = 4.0 * (std::sin(a * h) - a * h * std::cos(a * h)) / (a * a * a * h * h);
        // Int_{-T}^{0} (1 - z^2/T^2) e^{bz} dz
        const double e = std::exp(-b * T);
        const double zIntegral = 1.0 / b - 2.0 / (b * b * b * T * T) +
                                 e * (2.0 / (b * b * T) + 2.0 / (b * b * b * T * T));
        const double amplitude = a * 0.5 * B * xIntegral * zIntegral;
        return amplitude * amplitude;
    };
    return michellPrefactor(speed, rho, o.gravity) * waveAngleIntegral(amplitudeSquared, o);
}

}  // namespace sailtank
