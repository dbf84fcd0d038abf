#pragma once
// The O-O type boundary-fitted grid of the water round the hull (paper, "Grid generation",
// Fig. 6), regenerated at every time step from the hull surface r(Xs, theta) (Eq. 22), the
// attitude E(X) and the current free surface z = h(x, y).
//
// Topology (a spherical system whose inner "sphere" is the wetted hull):
//   i = 0 .. ni   lengthwise, from the fore end point FP (i = 0) to the aft end point AP (i = ni);
//                 on the outer boundary i is the polar angle alpha = pi i / ni from the bow axis.
//   j = 0 .. nj   girthwise, from the STARBOARD waterline (j = 0) under the keel to the PORT
//                 waterline (j = nj); on the outer boundary the azimuth beta below the free surface,
//                 0 at starboard, pi at port. (Starboard first makes (i, j, k) right-handed in the
//                 x-forward, y-port, z-up frame, so that cell volumes are positive and face areas
//                 point towards increasing index as StructuredGrid states.)
//   k = 0 .. nk   outward, from the hull (k = 0) to the hemisphere of radius R (k = nk).
// The faces j = 0 and j = nj are the starboard and port free-surface sheets (their nodes lie on
// z = h(x, y)). The node lines i = 0 and i = ni are the pole lines ahead of FP and behind AP, on
// the bow axis from the hull end to the outer sphere: every node (0, j, k) is the same point, so
// the i = 0 faces have zero area and the cells next to them are wedges. Appendages are not gridded.
//
// Generation steps:
//   1. FP, AP by repeated bisection (Fig. 9) and each station's waterlines by bisection (Fig. 8);
//   2. body surface grid on the wetted surface: stations Xs_i = Xs_mid + Xs_half cos(alpha_i)
//      (clustered at bow and stern), girth nodes at tanh-clustered arc-length fractions between
//      the waterlines (clustered at the waterline); nodes are hull parameters (Xs, theta) chosen
//      afresh each step, so they slip along the hull;
//   3. free-surface sheets from the waterline to the rim of the hemisphere, heights from h(x, y);
//   4. volume nodes along lines from each hull node to its outer node (algebraic, a Hermite-like
//      blend of the wall direction and the chord), leaving the hull along its normal (smoothed
//      over sharp stems and keels, turned into the free-surface sheet's direction near the
//      waterline, horizontal where the raised side of a heeled hull faces up) and turning
//      towards the chord over `normalExtent`, with a one-sided tanh stretching whose first cell
//      height is set per line. The lines are built in a flattened space where the free surface
//      is zeta = 0 and mapped by z = zeta + eta (1 + zeta / R), eta = h at the sheet, hull and
//      outer nodes, so the sheets lie on the free surface exactly; inside, eta = h at the node
//      or its transfinite interpolation from those edges (VolumeSurfaceMap), either way every
//      node under zeta = 0 under the free surface;
//   5. node velocities and face swept volumes from two successive grids (gridMotion), with the
//      exact discrete geometric conservation of StructuredGrid.
// Every node is a continuous function of the attitude and of h: no re-ordering, no index jumps.
#include <string>
#include <vector>

#include "solver/geometry/HullSurface.hpp"
#include "solver/geometry/WaterlineSearch.hpp"
#include "solver/grid/StructuredGrid.hpp"

namespace sailtank {

// How the volume nodes between the free-surface sheets follow the free surface, through the map
// z = zeta + eta (1 + zeta / R) from the flattened space where the free surface is zeta = 0:
//   AtNode       eta = h at the node: (nj - 1) nk evaluations of h a station;
//   Transfinite  eta interpolated over each station's (j, k) plane from h on the sheets, the
//                hull's tangent plane of h and the outer sphere (see OOGrid.cpp): no evaluation
//                of h inside, about 6x fewer in all. The sheet, hull and outer nodes are those
//                of AtNode; the inner nodes lie up to the wave height from AtNode's (the first
//                nodes off the hull about 1e-6 L in the CFD heave release).
enum class VolumeSurfaceMap { AtNode, Transfinite };

struct OOGridOptions {
    // Default 60 x 25 x 30 = 45,000 cells.
    int ni = 60;  // lengthwise cells, FP -> AP
    int nj = 25;  // girthwise cells, starboard waterline -> port waterline
    int nk = 30;  // cells from the hull to the outer boundary
    double referenceLength_m = 0.0;   // L [m]; required (> 0)
    double outerRadius = 3.0;         // R / L
    double firstCellHeight = 1.0e-3;  // wall-normal height of the first cell / L
    // Girth spacing at the waterline as a fraction of the uniform spacing 1 / nj (<= 1).
    double waterlineSpacing = 0.25;
    // Distance / L over which the k-lines leave the hull along its normal before they turn
    // towards the outer boundary.
    double normalExtent = 0.1;
    // Girth lines next to the waterline over which the departure direction turns from the
    // free-surface sheet's to the wall normal.
    int waterlineBlendCells = 3;
    // Jacobi passes that smooth the departure directions over the hull grid (sharp keels, stems),
    // for the default 60 x 25 hull grid; finer grids scale them with the square of the refinement.
    int directionSmoothing = 2;
    // Largest half angle at which the waterlines may meet an end section of the hull (a stem or
    // stern post) at FP or AP; a blunt end face under water (transom, bow face) is refused.
    double maxEndHalfAngle_deg = 45.0;
    // Points each side of the keel for the girth arc length of a section (0: 6 nj).
    int sectionSamples = 0;
    // Transfinite by default: it costs less (regeneration 3.6 % against 6.4 % of a 45k flow
    // step, the bench), and with its waterline tangent planes taking the slope of the node
    // under them (OOGrid.cpp) it ran both coupled IACC cases of session 7 (forced roll through
    // +-25 degrees, the hull released in pitch). Before that correction it folded the first girth
    // row of the IACC's 30 x 12 x 16 grid over the free-surface sheet in the CFD forced roll at
    // 1 degree of heel (cells of 1e-10 L^3, flow steps of 1e-11 L / U). AtNode keeps every volume
    // node under the surface at its own (x, y) by its flattened depth, whatever the attitude.
    VolumeSurfaceMap volumeSurfaceMap = VolumeSurfaceMap::Transfinite;
    // Nodes in metres (false) or in units of L for the non-dimensional flow solver (true).
    bool nondimensional = false;
    WaterlineOptions waterline;
};

// Sets ni, nj, nk in the default proportions 60 : 25 : 30 so that ni nj nk is close to `cells`
// (a session's "grid": {"cells": N}). Throws std::invalid_argument below 1000 cells.
void splitCellCount(int cells, OOGridOptions& options);

// First cell height / L for a target y+ from the flat-plate friction (ITTC-1957 line):
// u_tau = U sqrt(Cf / 2), y = y+ nu / u_tau, so y / L = y+ / (Re sqrt(Cf / 2)).
double firstCellHeightForYPlus(double yPlus, double reynolds);

// Distances from the hull / L of the nodes k = 0 ... nk along a wall-normal grid line of length
// lineLength / L, in the one-sided tanh stretching of generation step 4 (first cell
// options.firstCellHeight): the nominal wall distance of each k-face, which the grid's nodes
// follow near the hull where the line leaves it along the normal.
std::vector<double> wallNormalNodeDistances(const OOGridOptions& options, double lineLength);

// A block of faces of one direction d, face indices [begin, end) per axis as in
// StructuredGrid::faceIndex(d, i, j, k).
struct FaceBlock {
    int direction = 0;
    GridIndex begin, end;
    std::size_t count() const {
        return std::size_t(end.i - begin.i) * (end.j - begin.j) * (end.k - begin.k);
    }
};

struct OOGrid {
    StructuredGrid grid;
    Waterlines waterlines;             // FP, AP and the waterlines the grid was fitted to
    std::vector<HullPoint> hullNodes;  // hull parameters of the k = 0 nodes, index i + (ni+1) j
    double outerRadius = 0.0;          // R in grid units
    Vec3 centre = Vec3::Zero();        // centre of the outer hemisphere (grid units, z = 0)

    FaceBlock hullFaces() const;             // k = 0
    FaceBlock outerFaces() const;            // k = nk
    FaceBlock starboardSurfaceFaces() const; // j = 0
    FaceBlock portSurfaceFaces() const;      // j = nj
    FaceBlock forePoleFaces() const;         // i = 0: zero area, ahead of FP
    FaceBlock aftPoleFaces() const;          // i = ni: zero area, behind AP
};

class OOGridGenerator {
public:
    // Throws std::invalid_argument naming the option if an option is out of range.
    OOGridGenerator(const HullSurface& hull, OOGridOptions options);

    // The grid for the hull at `attitude` in the free surface `h` (ground frame, metres).
    // Throws std::runtime_error with the reason if the hull is out of the water, fully submerged,
    // heeled until the deck edge is immersed, has a blunt end face (transom) under water, or the
    // grid would have a non-positive cell.
    // `range`, when given, bounds h everywhere and spares the waterline search most of its
    // evaluations of h (the same waterlines, see SurfaceHeightRange).
    OOGrid generate(const Attitude& attitude, const FreeSurfaceHeight& h, const SurfaceHeightRange& range = {}) const;
    // The same into `grid`, reusing its storage when the sizes match (the time-stepping path:
    // keep two OOGrids and swap them). On an exception `grid` is left unusable.
    void generate(const Attitude& attitude, const FreeSurfaceHeight& h, OOGrid& grid,
                  const SurfaceHeightRange& range = {}) const;

    const OOGridOptions& options() const { return options_; }

private:
    // The outer node (i, j) relative to the hemisphere's centre and axis: polar angle alpha_i,
    // azimuth beta_j below the free surface, radius. Constant between steps, like tau.
    struct OuterNodeDirection {
        double cosAlpha = 0.0, sinAlpha = 0.0, cosBeta = 0.0, sinBeta = 0.0, radius = 0.0;
    };
    const HullSurface* hull_;
    OOGridOptions options_;
    std::vector<double> girthFraction_;  // tau_j: hull arc length and outer azimuth / pi
    std::vector<OuterNodeDirection> outerDirection_;  // index i + (ni + 1) j
};

// Node velocities and face swept volumes between two successive grids of the same size: the
// inputs the flow solver's moving-grid finite-volume terms need (GCL exact, see StructuredGrid).
struct GridNodeMotion {
    std::vector<Vec3> nodeVelocity;               // (x_after - x_before) / dt, node order
    std::array<std::vector<double>, 3> swept;     // as sweptVolumes(before, after)
};
GridNodeMotion gridMotion(const StructuredGrid& before, const StructuredGrid& after, double dt);

// Cell quality over the whole grid.
//   skewness: largest deviation from 90 degrees of the angles between a cell's mean i, j and k
//             edge vectors;
//   aspect ratio: longest over shortest mean edge vector of a cell;
//   wall non-orthogonality: angle between a hull face's normal and its mean k edge (the line
//   leaving the wall); below 90 degrees the line leaves on the water side;
//   closure: largest |sum of a cell's six outward face area vectors| / sum of their magnitudes.
// The maxima sit at isolated cells (the pole wedges, knife-edge stems and keels, the waterline
// corner of a heeled hull); the 95th percentiles say how the bulk of the grid is. For the wall
// it is taken off the two pole rings i = 0 and ni - 1 (wedge faces that meet the pole line at
// ~45 degrees by construction) and off the `waterlineBand` girth cells next to each waterline,
// where the lines turn from the free-surface sheet's direction to the normal (the sheet meets
// the hull at the local flare angle, far from 90 degrees on flat yacht ends).
struct GridQuality {
    std::size_t cells = 0;
    double minVolume = 0.0;
    double maxVolume = 0.0;
    double maxSkew_deg = 0.0;
    double meanSkew_deg = 0.0;
    double p95Skew_deg = 0.0;
    double maxAspect = 0.0;
    double maxWallNonOrthogonality_deg = 0.0;
    double meanWallNonOrthogonality_deg = 0.0;
    double p95WallNonOrthogonality_deg = 0.0;
    double maxClosure = 0.0;
    double totalVolume = 0.0;
};
GridQuality measureGridQuality(const OOGrid& grid, int waterlineBand = 3);

// VTK XML structured grid (.vts, ASCII), with the cell volumes as cell data. Throws
// std::runtime_error naming the path if it cannot be written.
void writeVtkStructuredGrid(const StructuredGrid& grid, const std::string& path);

}  // namespace sailtank
