#include "solver/tank/FreeSurface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sailtank {

FreeSurfaceSheet::FreeSurfaceSheet(int na_, int nb_) : na(na_), nb(nb_) {
    if (na < 1 || nb < 1) throw std::invalid_argument("FreeSurfaceSheet: sizes must be >= 1");
    const std::size_t n = std::size_t(na + 1) * (nb + 1);
    x.assign(n, 0.0);
    y.assign(n, 0.0);
    h.assign(n, 0.0);
}

namespace {

// d/ds of field f along one index at node n, second order: central inside, one-sided at ends.
double derivative(const std::vector<double>& f, int s, int count, std::size_t n, std::size_t stride) {
    if (s == 0) return -1.5 * f[n] + 2.0 * f[n + stride] - 0.5 * f[n + 2 * stride];
    if (s == count) return 1.5 * f[n] - 2.0 * f[n - stride] + 0.5 * f[n - 2 * stride];
    return 0.5 * (f[n + stride] - f[n - stride]);
}

}  // namespace

namespace {

// Inverse of d(x, y) / d(a, b) at node (a, b); false at a degenerate node (zero Jacobian).
bool inverseJacobian(const FreeSurfaceSheet& s, int a, int b, Eigen::Matrix2d& inverse) {
    const std::size_t n = s.index(a, b), sa = 1, sb = std::size_t(s.na + 1);
    Eigen::Matrix2d jac;
    jac << derivative(s.x, a, s.na, n, sa), derivative(s.x, b, s.nb, n, sb), derivative(s.y, a, s.na, n, sa),
        derivative(s.y, b, s.nb, n, sb);
    const double scale = jac.cwiseAbs().maxCoeff();
    if (std::abs(jac.determinant()) <= 1e-14 * scale * scale) return false;
    inverse = jac.inverse();
    return true;
}

// The relative velocity u - v in index units per time (contravariant components c_a, c_b).
Eigen::Vector2d indexVelocity(const Eigen::Matrix2d& inverse, const Vec3& u, const Vec3& v) {
    return inverse * Eigen::Vector2d(u.x() - v.x(), u.y() - v.y());
}

// d/ds of f along one index at node n, second order, from the upwind side of the transport
// velocity c (c > 0: information comes from lower indices); central where c = 0 or the upwind
// stencil leaves the sheet (then one-sided into it).
double upwindDerivative(const std::vector<double>& f, int s, int count, std::size_t n, std::size_t stride,
                        double c) {
    if (c > 0.0 && s >= 2) return 1.5 * f[n] - 2.0 * f[n - stride] + 0.5 * f[n - 2 * stride];
    if (c < 0.0 && s <= count - 2) return -1.5 * f[n] + 2.0 * f[n + stride] - 0.5 * f[n + 2 * stride];
    return derivative(f, s, count, n, stride);
}

void requireSheet(const FreeSurfaceSheet& s, std::size_t u, std::size_t v, const char* who) {
    if (s.na < 2 || s.nb < 2) throw std::invalid_argument(std::string(who) + ": sheet needs >= 3 nodes a side");
    if (u != s.nodeCount() || v != s.nodeCount())
        throw std::invalid_argument(std::string(who) + ": velocity arrays do not match the sheet");
}

}  // namespace

std::vector<Eigen::Vector2d> heightGradient(const FreeSurfaceSheet& s) {
    requireSheet(s, s.nodeCount(), s.nodeCount(), "heightGradient");
    std::vector<Eigen::Vector2d> grad(s.nodeCount(), Eigen::Vector2d::Zero());
    const std::size_t sa = 1, sb = std::size_t(s.na + 1);
#pragma omp parallel for schedule(static)
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a <= s.na; ++a) {
            const std::size_t n = s.index(a, b);
            Eigen::Matrix2d inv;
            if (!inverseJacobian(s, a, b, inv)) continue;
            const Eigen::RowVector2d dhdab(derivative(s.h, a, s.na, n, sa), derivative(s.h, b, s.nb, n, sb));
            grad[n] = (dhdab * inv).transpose();  // dh/d(x,y) = dh/d(a,b) [d(x,y)/d(a,b)]^-1
        }
    return grad;
}

std::vector<double> kinematicRate(const FreeSurfaceSheet& s, const std::vector<Vec3>& u,
                                  const std::vector<Vec3>& v) {
    requireSheet(s, u.size(), v.size(), "kinematicRate");
    // Eq. 9 in the sheet's (a, b) coordinates: (u - v) . grad h = c_a dh/da + c_b dh/db with the
    // contravariant relative velocity c; the derivatives upwinded on c (explicit Euler with
    // central transport would grow without bound).
    std::vector<double> rate(s.nodeCount());
    const std::size_t sa = 1, sb = std::size_t(s.na + 1);
#pragma omp parallel for schedule(static)
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a <= s.na; ++a) {
            const std::size_t n = s.index(a, b);
            rate[n] = u[n].z();
            Eigen::Matrix2d inv;
            if (!inverseJacobian(s, a, b, inv)) continue;  // degenerate node: no transport
            const Eigen::Vector2d c = indexVelocity(inv, u[n], v[n]);
            rate[n] -= c.x() * upwindDerivative(s.h, a, s.na, n, sa, c.x()) +
                       c.y() * upwindDerivative(s.h, b, s.nb, n, sb, c.y());
        }
    return rate;
}

namespace {

void requireRows(const FreeSurfaceSheet& s, const std::vector<int>& firstRow, const char* who) {
    if (!firstRow.empty() && firstRow.size() != std::size_t(s.nb + 1))
        throw std::invalid_argument(std::string(who) + ": firstRow needs one entry per sheet column");
}

}  // namespace

SheetLevel sheetLevel(const FreeSurfaceSheet& s) {
    SheetLevel out;
    for (int b = 0; b < s.nb; ++b)
        for (int a = 0; a < s.na; ++a) {
            const std::size_t n0 = s.index(a, b), n1 = s.index(a + 1, b), n2 = s.index(a + 1, b + 1),
                              n3 = s.index(a, b + 1);
            // Half the cross product of the diagonals: the area of the quad.
            const double area = 0.5 * std::abs((s.x[n2] - s.x[n0]) * (s.y[n3] - s.y[n1]) -
                                               (s.x[n3] - s.x[n1]) * (s.y[n2] - s.y[n0]));
            out.area += area;
            out.volume += area * 0.25 * (s.h[n0] + s.h[n1] + s.h[n2] + s.h[n3]);
        }
    return out;
}

std::vector<int> wallLayerRows(const FreeSurfaceSheet& s, double thickness) {
    std::vector<int> first(std::size_t(s.nb) + 1, 0);
    for (int b = 0; b <= s.nb; ++b) {
        const std::size_t w = s.index(0, b);
        int a = 0;
        while (a < s.na && std::hypot(s.x[s.index(a, b)] - s.x[w], s.y[s.index(a, b)] - s.y[w]) < thickness) ++a;
        first[b] = a;
    }
    return first;
}

namespace {

bool localColumn(const FreeSurfaceSheet& s, int b, int localColumns) { return b < localColumns || b > s.nb - localColumns; }

// |c_a| + |c_b| at node (a, b): the Courant number per unit time; 0 at a degenerate node.
double transportRate(const FreeSurfaceSheet& s, const std::vector<Vec3>& u, const std::vector<Vec3>& v, int a, int b) {
    Eigen::Matrix2d inv;
    if (!inverseJacobian(s, a, b, inv)) return 0.0;
    const std::size_t n = s.index(a, b);
    const Eigen::Vector2d c = indexVelocity(inv, u[n], v[n]);
    return std::abs(c.x()) + std::abs(c.y());
}

}  // namespace

std::vector<double> surfaceCourantNumbers(const FreeSurfaceSheet& s, const std::vector<Vec3>& u,
                                          const std::vector<Vec3>& v, double dt, const std::vector<int>& firstRow,
                                          int localColumns) {
    requireSheet(s, u.size(), v.size(), "surfaceCourant");
    requireRows(s, firstRow, "surfaceCourant");
    std::vector<double> courant(s.nodeCount(), 0.0);
    for (int b = 0; b <= s.nb; ++b)
        for (int a = firstRow.empty() ? 0 : firstRow[b]; a <= s.na && !localColumn(s, b, localColumns); ++a) {
            courant[s.index(a, b)] = dt * transportRate(s, u, v, a, b);
        }
    return courant;
}

SurfaceCourant surfaceCourant(const FreeSurfaceSheet& s, const std::vector<Vec3>& u, const std::vector<Vec3>& v,
                              double dt, const std::vector<int>& firstRow, int localColumns) {
    const std::vector<double> courant = surfaceCourantNumbers(s, u, v, dt, firstRow, localColumns);
    SurfaceCourant worst;
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a <= s.na; ++a)
            if (courant[s.index(a, b)] > worst.courant) worst = {courant[s.index(a, b)], a, b};
    return worst;
}

double WaveDampingZone::coefficient(double x, double y) const {
    if (strength <= 0.0 || outerRadius <= innerRadius) return 0.0;
    const double r = (Eigen::Vector2d(x, y) - centre).norm();
    if (r <= innerRadius) return 0.0;
    const double s = std::min(1.0, (r - innerRadius) / (outerRadius - innerRadius));
    return strength * s * s;
}

void advanceFreeSurface(FreeSurfaceSheet& s, const std::vector<Vec3>& u, const std::vector<Vec3>& v,
                        const WaveDampingZone& damping, double dt, const std::vector<int>& firstRow,
                        int localColumns, double courant) {
    requireRows(s, firstRow, "advanceFreeSurface");
    const auto rate = kinematicRate(s, u, v);
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a <= s.na; ++a) {
            const std::size_t n = s.index(a, b);
            const double step =
                localColumn(s, b, localColumns) ? dt / (1.0 + dt * transportRate(s, u, v, a, b) / courant) : dt;
            s.h[n] += step * (rate[n] - damping.coefficient(s.x[n], s.y[n]) * s.h[n]);
        }
    if (firstRow.empty()) return;
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a < firstRow[b]; ++a) s.h[s.index(a, b)] = s.h[s.index(firstRow[b], b)];
}

}  // namespace sailtank
