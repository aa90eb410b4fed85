#pragma once
// Which isobar pieces are cross-sections of the vessel: a piece that is a
// cap on the wall around a local pressure extremum (the stagnation point at
// a flow divider, a bump of the discrete pressure near the wall) separates
// no inlet from any outlet, and its center lies off the axis.
#include "IsobarSet.h"
#include "TetMesh.h"

#include <vector>

namespace fc {

// Sets IsobarPiece::CrossSection: the connected part of {p >= level} on the
// piece's high side must hold an inlet cap face, the part of {p < level} on
// its low side an outlet cap face; and no triangle may lie in a tetrahedron
// with a cap face (a piece cut by a cap is part of a section). Two sweeps of a union-find over the
// tetrahedra (descending, then ascending levels) answer every piece in
// O(tetrahedra log tetrahedra). A mesh without tagged cap faces (mesh.Faces,
// FaceBoundaryIds) leaves the side it cannot check marked true. Uses
// isobars.MeshFaces, finding them first when they are not set.
void MarkCrossSections(IsobarSet& isobars, const TetMesh& mesh, const std::vector<double>& pressure);

} // namespace fc
