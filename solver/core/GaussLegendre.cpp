#include "solver/core/GaussLegendre.hpp"

#include <cmath>
#include <stdexcept>

#include "solver/core/Attitude.hpp"

namespace sailtank {

QuadratureRule gaussLegendre(int n) {
    if (n < 1) throw std::invalid_argument("gaussLegendre: n must be >= 1");
    QuadratureRule r;
    r.node.resize(n);
    r.weight.resize(n);
    for (int m = 0; m < n; ++m) {
        double x = std::cos(kPi * (m + 0.75) / (n + 0.5));
        double dp = 1.0;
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
        r.node[m] = x;
        r.weight[m] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    return r;
}

QuadratureRule compositeGaussLegendre(double a, double b, int panels, int n) {
    const QuadratureRule g = gaussLegendre(n);
    QuadratureRule r;
    const double h = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
        const double mid = a + (p + 0.5) * h;
        for (int m = 0; m < n; ++m) {
            r.node.push_back(mid + 0.5 * h * g.node[m]);
            r.weight.push_back(0.5 * h * g.weight[m]);
        }
    }
    return r;
}

}  // namespace sailtank
