#pragma once
// The coupling of the fitted free surface with the flow solver on one side of a structured grid
// (the O-O grid's girthwise sheets j = 0 and j = nj, or the lid k = nk of a wave basin):
//   - the dynamic condition (paper Eq. 10): P = z / Fn^2 at the free-surface face centres, written
//     into the side's prescribed-pressure patch (zero normal velocity gradient is the
//     PrescribedPressure condition's velocity dummy);
//   - the fluid velocity on the surface nodes for the kinematic condition (Eq. 9).
// Sheet nodes (a, b) follow the patch convention of FlowModel: a along direction (d + 1) % 3 and b
// along (d + 2) % 3 of the side's normal direction d, so sheet cell (a, b) is patch face (a, b).
#include <array>
#include <vector>

#include "solver/flow/FlowModel.hpp"
#include "solver/grid/StructuredGrid.hpp"
#include "solver/tank/FreeSurface.hpp"

namespace sailtank {

// The grid node (i, j, k) of sheet node (a, b) on `side`.
GridIndex sheetNode(const StructuredGrid& grid, GridSide side, int a, int b);

// The sheet of the side's nodes: x, y and h = z of the grid nodes.
FreeSurfaceSheet sheetOfSide(const StructuredGrid& grid, GridSide side);

// Eq. 10 on the side's faces: P = z_face / Fn^2 (p = 0 on the surface, gravity folded into P),
// in patch face order a + na b.
std::vector<double> surfacePressure(const StructuredGrid& grid, GridSide side, double froudeNumber);

// The fluid velocity on every sheet node: on each surface face the adjacent cell's velocity with
// its normal component replaced by the face's divergence-free volume flux F / |S| (the flux the
// projection made consistent), then averaged over the faces that meet at the node.
std::vector<Vec3> surfaceNodeVelocity(const StructuredGrid& grid, GridSide side,
                                      const std::vector<Vec3>& cellVelocity,
                                      const std::array<std::vector<double>, 3>& faceFlux);

// Horizontal node velocity (x_after - x_before) / dt of the sheet nodes (Eq. 9's v).
std::vector<Vec3> sheetNodeVelocity(const FreeSurfaceSheet& before, const FreeSurfaceSheet& after,
                                    double dt);

}  // namespace sailtank
