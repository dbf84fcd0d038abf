#pragma once
// The eddy viscosity nu_t of every control volume of a structured grid, for the flow solver's
// stress tensor (paper Eq. 3, T = -(u - v) u - P I + (1/Re + nu_t)(grad u + grad u^T)),
// non-dimensional (L, U).
//
// The model is the session's numerics.turbulence_model (the session file's spelling on the left):
//   laminar        nu_t = 0;
//   baldwin_lomax  Baldwin-Lomax on every wall-normal grid line (BaldwinLomax.hpp);
//   smagorinsky    Smagorinsky SGS with van Driest damping (Smagorinsky.hpp);
//   hybrid         the paper's Eq. 11 blend of the two along the hull (HybridBlending.hpp).
//
// Wall lines. One side of the grid is the wall (the hull is k = 0 of the paper's O-O grid, but any
// side can be): WallSide names the direction d normal to it and whether it is index 0 or n_d.
// Every wall face starts a grid line of cells going out along d; the other two directions a < b
// index the faces, face = ia + n_a * ib (d = 0: (j, k); d = 1: (i, k); d = 2: (i, j)).
// Along a line, a cell's wall distance y is its centre's distance from the plane of the wall face
// (along the face's unit normal; from the face centre itself where the face is degenerate, as at
// an O-O grid's poles). That is exact at the wall and, on a convex hull, a lower bound of the
// distance to the hull further out, where the models hardly depend on it (|omega| -> 0, F_kleb ->
// 0, y+ large). The wall's friction velocity is found from the first cell through the wall law
// (WallLaw.hpp). Faces marked as not a wall (a slip or inflow part of the same side) get
// no Baldwin-Lomax viscosity (it needs a wall) and no van Driest damping (y+ infinite).
#include <vector>

#include "solver/core/Attitude.hpp"
#include "solver/flow/turbulence/BaldwinLomax.hpp"
#include "solver/flow/turbulence/HybridBlending.hpp"
#include "solver/flow/turbulence/Smagorinsky.hpp"
#include "solver/flow/turbulence/WallLaw.hpp"
#include "solver/grid/StructuredGrid.hpp"

namespace sailtank::turbulence {

enum class TurbulenceModel { Laminar, BaldwinLomax, Smagorinsky, Hybrid };

struct WallSide {
    int direction = 2;        // d: 0 (i), 1 (j) or 2 (k)
    bool atMaxIndex = false;  // the wall is node index n_d of direction d instead of 0
    // Optional, one entry per wall face (face index above): 0 where the face is not a wall.
    // Empty: every face of the side is a wall.
    std::vector<char> isWall;

    int lineLength(const StructuredGrid& g) const;  // n_d, cells per line
    int faceCountA(const StructuredGrid& g) const;  // n_a
    int faceCountB(const StructuredGrid& g) const;  // n_b
    std::size_t faceCount(const StructuredGrid& g) const;
    // Cell m = 0, 1, ... out from wall face (ia, ib).
    GridIndex cell(const StructuredGrid& g, int ia, int ib, int m) const;
    // The wall face (ia, ib), as the node index along d and the cell index along a and b.
    GridIndex face(const StructuredGrid& g, int ia, int ib) const;
};

struct TurbulenceOptions {
    TurbulenceModel model = TurbulenceModel::Hybrid;
    BaldwinLomaxConstants baldwinLomax{};
    SmagorinskyConstants smagorinsky{};
    SpaldingLaw wallLaw{};
    HullStations stations{};  // used by the hybrid model only
};

struct EddyViscosityField {
    std::vector<double> nuT;                // per cell (grid.cellIndex)
    std::vector<double> wallDistance;       // per cell, to its line's wall face
    std::vector<double> yPlus;              // per cell; infinity on lines of non-wall faces
    std::vector<double> frictionVelocity;   // per wall face; 0 on non-wall faces
};

// nu_t of every cell for the flow state given per cell (grid.cellIndex): the velocity gradient
// gradU(r, c) = d u_r / d x_c and the velocity u, in the grid's frame; wallVelocity per wall face
// (the hull's rigid-body velocity there, in the same frame); Re = U L / nu. Throws
// std::invalid_argument on inconsistent sizes, a bad wall side, Re <= 0, or (hybrid) bad stations.
// The lines are independent and computed in parallel (OpenMP).
EddyViscosityField computeEddyViscosity(const StructuredGrid& grid, const WallSide& wall,
                                        const std::vector<Mat3>& gradU,
                                        const std::vector<Vec3>& velocity,
                                        const std::vector<Vec3>& wallVelocity, double reynolds,
                                        const TurbulenceOptions& options);

// Delta of the SGS model: the smallest distance between the centres of opposite faces of the cell.
double minimumSpacing(const StructuredGrid& grid, int i, int j, int k);

}  // namespace sailtank::turbulence
