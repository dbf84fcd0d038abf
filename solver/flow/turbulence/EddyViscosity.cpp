#include "solver/flow/turbulence/EddyViscosity.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/flow/FiniteVolumeMetrics.hpp"

namespace sailtank::turbulence {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::array<int, 3> extents(const StructuredGrid& g) { return {g.ni(), g.nj(), g.nk()}; }
// The side's face axes, as FlowModel::patchOfFaces indexes a side: a = (d+1)%3, b = (d+2)%3.
int dirA(int d) { return (d + 1) % 3; }
int dirB(int d) { return (d + 2) % 3; }

GridIndex toGridIndex(const std::array<int, 3>& idx) { return {idx[0], idx[1], idx[2]}; }

void requireSize(std::size_t got, std::size_t expected, const char* what) {
    if (got != expected)
        throw std::invalid_argument(std::string("computeEddyViscosity: ") + what + " has " +
                                    std::to_string(got) + " entries, expected " +
                                    std::to_string(expected));
}

}  // namespace

int WallSide::lineLength(const StructuredGrid& g) const { return extents(g)[direction]; }
int WallSide::faceCountA(const StructuredGrid& g) const { return extents(g)[dirA(direction)]; }
int WallSide::faceCountB(const StructuredGrid& g) const { return extents(g)[dirB(direction)]; }
std::size_t WallSide::faceCount(const StructuredGrid& g) const {
    return std::size_t(faceCountA(g)) * faceCountB(g);
}

GridIndex WallSide::cell(const StructuredGrid& g, int ia, int ib, int m) const {
    std::array<int, 3> idx{};
    idx[dirA(direction)] = ia;
    idx[dirB(direction)] = ib;
    idx[direction] = atMaxIndex ? lineLength(g) - 1 - m : m;
    return toGridIndex(idx);
}

GridIndex WallSide::face(const StructuredGrid& g, int ia, int ib) const {
    std::array<int, 3> idx{};
    idx[dirA(direction)] = ia;
    idx[dirB(direction)] = ib;
    idx[direction] = atMaxIndex ? lineLength(g) : 0;
    return toGridIndex(idx);
}

double minimumSpacing(const StructuredGrid& g, int i, int j, int k) {
    // Face centres are node averages: the centre of face (d, +) minus that of face (d, -) is the
    // mean over the cell's 8 nodes of +-node/4 by the node's side along d.
    std::array<Vec3, 3> span{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    for (int c = 0; c < 2; ++c)
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a) {
                const Vec3& p = g.node(i + a, j + b, k + c);
                span[0] += a ? p : Vec3(-p);
                span[1] += b ? p : Vec3(-p);
                span[2] += c ? p : Vec3(-p);
            }
    return 0.25 * std::min({span[0].norm(), span[1].norm(), span[2].norm()});
}

EddyViscosityField computeEddyViscosity(const StructuredGrid& grid, const WallSide& wall,
                                        const std::vector<Mat3>& gradU,
                                        const std::vector<Vec3>& velocity,
                                        const std::vector<Vec3>& wallVelocity, double reynolds,
                                        const TurbulenceOptions& options) {
    if (wall.direction < 0 || wall.direction > 2)
        throw std::invalid_argument("computeEddyViscosity: wall direction " +
                                    std::to_string(wall.direction) + ", expected 0, 1 or 2");
    if (!(reynolds > 0.0))
        throw std::invalid_argument("computeEddyViscosity: Re = " + std::to_string(reynolds) +
                                    ", expected > 0");
    const std::size_t nCells = grid.cellCount(), nFaces = wall.faceCount(grid);
    requireSize(gradU.size(), nCells, "the velocity gradient");
    requireSize(velocity.size(), nCells, "the velocity");
    requireSize(wallVelocity.size(), nFaces, "the wall velocity");
    if (!wall.isWall.empty()) requireSize(wall.isWall.size(), nFaces, "the wall mask");
    const TurbulenceModel model = options.model;
    if (model == TurbulenceModel::Hybrid) options.stations.validate();

    EddyViscosityField out;
    out.nuT.assign(nCells, 0.0);
    out.wallDistance.assign(nCells, 0.0);
    out.yPlus.assign(nCells, kInfinity);
    out.frictionVelocity.assign(nFaces, 0.0);

    const bool needBL = model == TurbulenceModel::BaldwinLomax || model == TurbulenceModel::Hybrid;
    const bool needSGS = model == TurbulenceModel::Smagorinsky || model == TurbulenceModel::Hybrid;
    const int nLine = wall.lineLength(grid), nA = wall.faceCountA(grid);
    const long long nLines = static_cast<long long>(nFaces);

    // Lines are threaded only where the grid is large enough to pay for it (FiniteVolumeMetrics).
#pragma omp parallel if (nCells >= kParallelMinimum)
    {
        std::vector<double> y(nLine), vort(nLine), speed(nLine), nuBL(nLine);
        std::vector<std::size_t> cellOf(nLine);
#pragma omp for schedule(static)
        for (long long line = 0; line < nLines; ++line) {
            const int ia = int(line % nA), ib = int(line / nA);
            const bool isWall = wall.isWall.empty() || wall.isWall[line] != 0;
            const GridIndex f = wall.face(grid, ia, ib);
            const Vec3 fc = grid.faceCentre(wall.direction, f.i, f.j, f.k);
            const Vec3 area = grid.faceArea(wall.direction, f.i, f.j, f.k);
            const double areaNorm = area.norm();
            const Vec3 normal = areaNorm > 0.0 ? Vec3(area / areaNorm) : Vec3::Zero();
            const Vec3 uWall = wallVelocity[line];

            for (int m = 0; m < nLine; ++m) {
                const GridIndex c = wall.cell(grid, ia, ib, m);
                const std::size_t ci = grid.cellIndex(c.i, c.j, c.k);
                cellOf[m] = ci;
                const Vec3 r = grid.centre(c.i, c.j, c.k) - fc;
                y[m] = areaNorm > 0.0 ? std::abs(r.dot(normal)) : r.norm();
                speed[m] = (velocity[ci] - uWall).norm();
                vort[m] = vorticityMagnitude(gradU[ci]);
                out.wallDistance[ci] = y[m];
            }
            double uTau = 0.0;
            if (isWall && nLine > 0) {
                const Vec3 rel = velocity[cellOf[0]] - uWall;
                const Vec3 tangential = rel - rel.dot(normal) * normal;
                uTau = frictionVelocity(tangential.norm(), y[0], reynolds, options.wallLaw);
                out.frictionVelocity[line] = uTau;
                for (int m = 0; m < nLine; ++m) out.yPlus[cellOf[m]] = yPlus(y[m], uTau, reynolds);
            }
            if (needBL && isWall) baldwinLomax(y, vort, speed, uTau, reynolds, options.baldwinLomax, nuBL);
            else std::fill(nuBL.begin(), nuBL.end(), 0.0);

            for (int m = 0; m < nLine; ++m) {
                const std::size_t ci = cellOf[m];
                double nuSGS = 0.0;
                if (needSGS) {
                    const GridIndex c = wall.cell(grid, ia, ib, m);
                    nuSGS = smagorinskyViscosity(minimumSpacing(grid, c.i, c.j, c.k),
                                                 strainRateMagnitude(gradU[ci]), out.yPlus[ci],
                                                 options.smagorinsky);
                }
                switch (model) {
                    case TurbulenceModel::Laminar: break;
                    case TurbulenceModel::BaldwinLomax: out.nuT[ci] = nuBL[m]; break;
                    case TurbulenceModel::Smagorinsky: out.nuT[ci] = nuSGS; break;
                    case TurbulenceModel::Hybrid:
                        out.nuT[ci] = options.stations.eddyViscosity(
                            options.stations.axis.dot(grid.centres()[ci]), nuBL[m], nuSGS);
                        break;
                }
            }
        }
    }
    return out;
}

}  // namespace sailtank::turbulence
