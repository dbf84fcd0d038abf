#pragma once
// Gauss-Legendre quadrature: n nodes and weights on [-1, 1], exact for polynomials of degree
// 2n - 1. Nodes by Newton iteration on the Legendre polynomial P_n.
#include <vector>

namespace sailtank {

struct QuadratureRule {
    std::vector<double> node, weight;
};

QuadratureRule gaussLegendre(int n);

// A composite rule on [a, b]: `panels` equal panels of the n-point rule.
QuadratureRule compositeGaussLegendre(double a, double b, int panels, int n);

}  // namespace sailtank
