#include "solver/tank/MichellWaveResistance.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "solver/core/Attitude.hpp"

namespace sailtank {

namespace {

// 8-point Gauss-Legendre rule on [-1, 1], nodes found by Newton iteration on P_8.
struct GaussRule {
    std::array<double, 8> node{}, weight{};
    GaussRule() {
        const int n = 8;
        for (int m = 0; m < n; ++m) {
            double x = std::cos(kPi * (m + 0.75) / (n + 0.5));
            double dp = 0.0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1.0, p1 = x;
                for (int k = 2; k <= n; ++k) {
                    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (x * p1 - p0) / (x * x - 1.0);
                const double dx = p1 / dp;
                x -= dx;
                if (std::abs(dx) < 1e-16) break;
            }
            node[m] = x;
            weight[m] = 2.0 / ((1.0 - x * x) * dp * dp);
        }
    }
};

const GaussRule& gauss() {
    static const GaussRule rule;
    return rule;
}

// Points and weights of a composite Gauss rule on [a, b] with `panels` equal panels.
void compositeRule(double a, double b, int panels, std::vector<double>& x, std::vector<double>& w) {
    const auto& g = gauss();
    x.clear();
    w.clear();
    const double h = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
        const double mid = a + (p + 0.5) * h;
        for (int m = 0; m < 8; ++m) {
            x.push_back(mid + 0.5 * h * g.node[m]);
            w.push_back(0.5 * h * g.weight[m]);
        }
    }
}

// Int_1^inf F(lambda) lambda^2 / sqrt(lambda^2 - 1) dlambda with lambda = cosh t, which removes
// the inverse-square-root singularity at lambda = 1 (dlambda / sqrt(lambda^2 - 1) = dt).
template <class F>
double waveAngleIntegral(F&& amplitudeSquared, const MichellOptions& o) {
    std::vector<double> t, w;
    compositeRule(0.0, std::acosh(o.lambdaMax), o.lambdaPanels, t, w);
    double sum = 0.0;
    for (std::size_t n = 0; n < t.size(); ++n) {
        const double lambda = std::cosh(t[n]);
        sum += w[n] * amplitudeSquared(lambda) * lambda * lambda;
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
    std::vector<double> xs, wx, zs, wz;
    compositeRule(hull.xAft, hull.xFore, o.xPanels, xs, wx);
    compositeRule(-hull.draft, 0.0, o.zPanels, zs, wz);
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
