#pragma once
// Writes a VolumeMesh as Gmsh MSH 4.1 ASCII: one volume entity (dim 3, tag 1) holding every node
// and element; one element block per type present, in the order tetrahedra (type 4), hexahedra
// (5), prisms (6), pyramids (7); elements numbered from 1 in that order. Corner order is Gmsh's
// (see core/hex/volume_mesh.h). \throw Error(kIo) if the file cannot be written,
// Error(kInvalidInput) if an element index is out of range.
// Thread-safety: re-entrant.

#include <ostream>
#include <string>

#include "core/hex/volume_mesh.h"

namespace dcquad {

void write_volume_msh(std::ostream& out, const VolumeMesh& mesh);
void write_volume_msh(const std::string& path, const VolumeMesh& mesh);

}  // namespace dcquad
