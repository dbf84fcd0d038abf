#include "solver/tank/FreeSurfaceCoupling.hpp"

#include <stdexcept>

namespace sailtank {

namespace {

std::array<int, 3> cellCounts(const StructuredGrid& g) { return {g.ni(), g.nj(), g.nk()}; }

// Index triple with the side's normal index fixed (node or face index `along`) and (a, b).
std::array<int, 3> onSide(GridSide side, int along, int a, int b) {
    const int d = sideDirection(side);
    std::array<int, 3> q{};
    q[d] = along;
    q[(d + 1) % 3] = a;
    q[(d + 2) % 3] = b;
    return q;
}

}  // namespace

GridIndex sheetNode(const StructuredGrid& g, GridSide side, int a, int b) {
    const int d = sideDirection(side);
    const auto q = onSide(side, sideIsMax(side) ? cellCounts(g)[d] : 0, a, b);
    return {q[0], q[1], q[2]};
}

FreeSurfaceSheet sheetOfSide(const StructuredGrid& g, GridSide side) {
    const int d = sideDirection(side);
    const auto n = cellCounts(g);
    FreeSurfaceSheet s(n[(d + 1) % 3], n[(d + 2) % 3]);
    for (int b = 0; b <= s.nb; ++b)
        for (int a = 0; a <= s.na; ++a) {
            const GridIndex q = sheetNode(g, side, a, b);
            const Vec3& x = g.node(q.i, q.j, q.k);
            const std::size_t m = s.index(a, b);
            s.x[m] = x.x();
            s.y[m] = x.y();
            s.h[m] = x.z();
        }
    return s;
}

std::vector<double> surfacePressure(const StructuredGrid& g, GridSide side, double froudeNumber) {
    if (!(froudeNumber > 0.0)) throw std::invalid_argument("surfacePressure: Froude number must be > 0");
    const int d = sideDirection(side);
    const auto n = cellCounts(g);
    const int na = n[(d + 1) % 3], nb = n[(d + 2) % 3];
    const int face = sideIsMax(side) ? n[d] : 0;
    std::vector<double> P(std::size_t(na) * nb);
    for (int b = 0; b < nb; ++b)
        for (int a = 0; a < na; ++a) {
            const auto q = onSide(side, face, a, b);
            P[std::size_t(a) + std::size_t(na) * b] =
                g.faceCentre(d, q[0], q[1], q[2]).z() / (froudeNumber * froudeNumber);
        }
    return P;
}

std::vector<Vec3> surfaceNodeVelocity(const StructuredGrid& g, GridSide side,
                                      const std::vector<Vec3>& cellVelocity,
                                      const std::array<std::vector<double>, 3>& faceFlux) {
    const int d = sideDirection(side);
    const auto n = cellCounts(g);
    const int na = n[(d + 1) % 3], nb = n[(d + 2) % 3];
    const int face = sideIsMax(side) ? n[d] : 0;
    const int cell = sideIsMax(side) ? n[d] - 1 : 0;
    std::vector<Vec3> sum(std::size_t(na + 1) * (nb + 1), Vec3::Zero());
    std::vector<double> weight(sum.size(), 0.0);
    for (int b = 0; b < nb; ++b)
        for (int a = 0; a < na; ++a) {
            const auto f = onSide(side, face, a, b);
            const auto c = onSide(side, cell, a, b);
            const Vec3& S = g.faceArea(d, f[0], f[1], f[2]);
            const double s2 = S.squaredNorm();
            Vec3 u = cellVelocity[g.cellIndex(c[0], c[1], c[2])];
            if (s2 > 0.0) u += (faceFlux[d][g.faceIndex(d, f[0], f[1], f[2])] - u.dot(S)) / s2 * S;
            // Faces of zero area (pole wedges) carry no information on the normal velocity.
            const double w = s2 > 0.0 ? 1.0 : 1e-12;
            for (int db = 0; db < 2; ++db)
                for (int da = 0; da < 2; ++da) {
                    const std::size_t m = std::size_t(a + da) + std::size_t(na + 1) * (b + db);
                    sum[m] += w * u;
                    weight[m] += w;
                }
        }
    for (std::size_t m = 0; m < sum.size(); ++m) sum[m] /= weight[m];
    return sum;
}

std::vector<Vec3> sheetNodeVelocity(const FreeSurfaceSheet& before, const FreeSurfaceSheet& after,
                                    double dt) {
    if (before.nodeCount() != after.nodeCount())
        throw std::invalid_argument("sheetNodeVelocity: sheets differ in size");
    std::vector<Vec3> v(before.nodeCount());
    for (std::size_t m = 0; m < v.size(); ++m)
        v[m] = Vec3((after.x[m] - before.x[m]) / dt, (after.y[m] - before.y[m]) / dt, 0.0);
    return v;
}

}  // namespace sailtank
