#pragma once
// The fitted free surface z = h(x, y, t) on a structured sheet of grid nodes (the girthwise end
// faces of the O-O grid), with the kinematic condition in its moving-grid form (paper Eq. 9):
//   dh/dt|node = u3 - (u1 - v1) dh/dx - (u2 - v2) dh/dy,
// u the fluid velocity and v the node velocity, and a damping zone near the outer boundary that
// lets waves leave without reflecting.
#include <cstddef>
#include <vector>

#include "solver/core/Attitude.hpp"

namespace sailtank {

// Nodes (a, b), 0 <= a <= na, 0 <= b <= nb, stored a-fastest; x, y horizontal, h the height.
struct FreeSurfaceSheet {
    int na = 0, nb = 0;
    std::vector<double> x, y, h;

    FreeSurfaceSheet() = default;
    FreeSurfaceSheet(int na_, int nb_);
    std::size_t index(int a, int b) const { return std::size_t(a) + std::size_t(na + 1) * b; }
    std::size_t nodeCount() const { return x.size(); }
};

// Horizontal gradient (dh/dx, dh/dy) at every node by the chain rule through the sheet's
// (a, b) -> (x, y) map: second-order central differences inside, one-sided at the edges.
// A degenerate node (zero Jacobian, e.g. on a pole line) gets a zero gradient.
std::vector<Eigen::Vector2d> heightGradient(const FreeSurfaceSheet& sheet);

// Eq. 9: the rate of change of h following each node, the transport term upwinded (second order)
// on the relative velocity u - v in the sheet's index directions.
std::vector<double> kinematicRate(const FreeSurfaceSheet& sheet, const std::vector<Vec3>& fluidVelocity,
                                  const std::vector<Vec3>& nodeVelocity);

// The hull's wall layer on a sheet whose rows a = 0 lie on the hull (the waterline): per column b,
// the first row a whose node is at least `thickness` from the column's node a = 0 (in x, y).
// The rows below it are spaced for the boundary layer (a y+ ~ 1 first cell is 1e-5 L), not for
// waves, and at the no-slip wall itself Eq. 9 is singular (the moving contact line): there h is
// not transported but taken from that first row (zero slope normal to the hull), and the rows do
// not limit the time step.
std::vector<int> wallLayerRows(const FreeSurfaceSheet& sheet, double thickness);

// Plan area of a sheet and the integral of h over it (its cells as bilinear quads, h at the
// cell the mean of its corners): the mean level over sheets is the sum of one over the other.
struct SheetLevel {
    double area = 0.0, volume = 0.0;
};
SheetLevel sheetLevel(const FreeSurfaceSheet& sheet);

// Largest dt (|c_a| + |c_b|) over the nodes, c the relative velocity in index units per time: the
// Courant number of Eq. 9's transport for time step dt, and the node (a, b) where it is. Rows
// a < firstRow[b] are skipped (wallLayerRows; empty: none), and so are the localColumns first and
// last columns b (advanceFreeSurface's local step).
struct SurfaceCourant {
    double courant = 0.0;
    int a = 0, b = 0;
};
SurfaceCourant surfaceCourant(const FreeSurfaceSheet& sheet, const std::vector<Vec3>& fluidVelocity,
                              const std::vector<Vec3>& nodeVelocity, double dt,
                              const std::vector<int>& firstRow = {}, int localColumns = 0);
// The same Courant number at every node (0 at a skipped or degenerate node).
std::vector<double> surfaceCourantNumbers(const FreeSurfaceSheet& sheet, const std::vector<Vec3>& fluidVelocity,
                                          const std::vector<Vec3>& nodeVelocity, double dt,
                                          const std::vector<int>& firstRow = {}, int localColumns = 0);

// Relaxation of h towards the undisturbed level in an annulus r0 < r < r1 about `centre`:
// dh/dt += -mu(r) h, mu = strength * ((r - r0) / (r1 - r0))^2 (zero inside r0).
struct WaveDampingZone {
    Eigen::Vector2d centre{0.0, 0.0};
    double innerRadius = 0.0;
    double outerRadius = 0.0;
    double strength = 0.0;  // 1 / time unit

    double coefficient(double x, double y) const;
};

// One explicit Euler step of Eq. 9 with damping (the paper's first-order time discretisation);
// rows a < firstRow[b] then take the height of row firstRow[b] (wallLayerRows; empty: none). The
// localColumns first and last columns b (the pole lines of the O-O grid's sheets) advance at the
// local step dt / (1 + dt lambda / courant), lambda = |c_a| + |c_b| the node's rate of transport
// in index units: their Courant number stays under `courant` at any dt, and a steady state is
// left as it is (only the rate is scaled); their transient lags where dt exceeds their own limit.
void advanceFreeSurface(FreeSurfaceSheet& sheet, const std::vector<Vec3>& fluidVelocity,
                        const std::vector<Vec3>& nodeVelocity, const WaveDampingZone& damping,
                        double dt, const std::vector<int>& firstRow = {}, int localColumns = 0,
                        double courant = 0.5);

}  // namespace sailtank
