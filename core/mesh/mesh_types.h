#pragma once
// OpenMesh mesh types used by the processing stages: a triangle mesh and a polygon mesh with
// double-precision points and the status attributes that deletion, collapse and flip need.
// Include this only where half-edge connectivity is needed: OpenMesh is slow to compile.

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "core/mesh/indexed_mesh.h"

namespace dcquad {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

inline Vec3 to_eigen(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
inline OpenMesh::Vec3d to_om(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

// Builds a triangle mesh from a soup. \pre the soup is all-triangle, manifold and consistently
// oriented (what repair_mesh returns). \throw Error(kTopology) when OpenMesh refuses a face.
TriMesh to_trimesh(const IndexedMesh& mesh);
// Builds a polygon mesh. Same pre-condition and throw as to_trimesh.
PolyMesh to_polymesh(const IndexedMesh& mesh);
// Compacts (skips deleted elements) and returns the soup; vertex order is handle order.
IndexedMesh to_indexed(const TriMesh& mesh);
IndexedMesh to_indexed(const PolyMesh& mesh);

}  // namespace dcquad
