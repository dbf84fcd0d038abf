// Gauss-Legendre rules integrate polynomials of degree 2n - 1 exactly, and fail at degree 2n.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/core/GaussLegendre.hpp"

using namespace sailtank;

TEST(GaussLegendre, ExactToDegreeTwoNMinusOne) {
    for (int n : {1, 2, 5, 8, 16}) {
        const QuadratureRule r = gaussLegendre(n);
        double worst = 0.0;
        for (int degree = 0; degree <= 2 * n - 1; ++degree) {
            double sum = 0.0;
            for (int m = 0; m < n; ++m) sum += r.weight[m] * std::pow(r.node[m], degree);
            const double exact = degree % 2 ? 0.0 : 2.0 / (degree + 1);
            worst = std::max(worst, std::abs(sum - exact));
        }
        double beyond = 0.0;  // x^(2n) is not integrated exactly
        for (int m = 0; m < n; ++m) beyond += r.weight[m] * std::pow(r.node[m], 2 * n);
        std::printf("n %2d: worst error to degree %2d: %.2e; degree %2d error %.2e\n", n, 2 * n - 1,
                    worst, 2 * n, std::abs(beyond - 2.0 / (2 * n + 1)));
        EXPECT_LT(worst, 1e-14);
        EXPECT_GT(std::abs(beyond - 2.0 / (2 * n + 1)), 1e-12);  // far above round-off
    }
}

TEST(GaussLegendre, CompositeRuleIntegratesOnAnInterval) {
    const QuadratureRule r = compositeGaussLegendre(0.0, 3.0, 7, 8);
    double sum = 0.0;
    for (std::size_t m = 0; m < r.node.size(); ++m) sum += r.weight[m] * std::exp(r.node[m]);
    std::printf("int_0^3 e^x: %.15f, exact %.15f\n", sum, std::exp(3.0) - 1.0);
    EXPECT_NEAR(sum, std::exp(3.0) - 1.0, 1e-12);
}
