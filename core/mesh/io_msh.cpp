// Gmsh MSH 4.1 ASCII (write only): one surface entity (dim 2, tag 1) holding every node and
// element. Triangles are element type 2, quads type 3; polygons with more than 4 corners are
// fan-triangulated from their first corner into type-2 elements. Elements are numbered from 1,
// the triangle block (input triangles and fans, in face order) first, then the quad block.

#include <algorithm>
#include <ostream>
#include <string>

#include "core/error.h"
#include "core/mesh/io_formats.h"

namespace dcquad::io_detail {

void put_msh_preamble(OutBuffer& buf, const std::vector<Vec3>& points, int entity_dim) {
  const std::size_t nv = points.size();
  buf.put("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  // Entities: one of dimension entity_dim with the bounding box; no others.
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (nv > 0) {
    lo = hi = points.front();
    for (const Vec3& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  buf.put("$Entities\n");
  for (int d = 0; d < 4; ++d) {
    if (d > 0) buf.put(' ');
    buf.put(d == entity_dim ? '1' : '0');
  }
  buf.put("\n1 ");
  buf.put_point(lo);
  buf.put(' ');
  buf.put_point(hi);
  buf.put(" 0 0\n$EndEntities\n");
  // Nodes: one block on that entity, tags 1..nv, then the coordinates.
  buf.put("$Nodes\n");
  if (nv == 0) {
    buf.put("0 0 0 0\n");
  } else {
    buf.put("1 ");
    buf.put_uint(nv);
    buf.put(" 1 ");
    buf.put_uint(nv);
    buf.put('\n');
    buf.put_uint(static_cast<std::uint64_t>(entity_dim));
    buf.put(" 1 0 ");
    buf.put_uint(nv);
    buf.put('\n');
    for (std::size_t i = 1; i <= nv; ++i) {
      buf.put_uint(i);
      buf.put('\n');
    }
    for (const Vec3& p : points) {
      buf.put_point(p);
      buf.put('\n');
    }
  }
  buf.put("$EndNodes\n");
}

void write_msh(std::ostream& out, const IndexedMesh& mesh) {
  std::size_t triangles = 0, quads = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t d = mesh.face_degree(f);
    if (d < 3)
      throw Error(ErrorKind::kInvalidInput, "cannot write MSH: face " + std::to_string(f) +
                                                " has " + std::to_string(d) + " vertices");
    if (d == 4)
      ++quads;
    else
      triangles += d - 2;
  }
  const std::size_t ne = triangles + quads;

  OutBuffer buf(out);
  put_msh_preamble(buf, mesh.points, 2);

  // Elements: one block per element type present.
  buf.put("$Elements\n");
  const int blocks = (triangles > 0 ? 1 : 0) + (quads > 0 ? 1 : 0);
  buf.put_uint(static_cast<std::uint64_t>(blocks));
  buf.put(' ');
  buf.put_uint(ne);
  buf.put(ne > 0 ? " 1 " : " 0 ");
  buf.put_uint(ne);
  buf.put('\n');
  std::uint64_t tag = 1;
  auto element = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, const std::uint32_t* d) {
    buf.put_uint(tag++);
    for (std::uint32_t v : {a, b, c}) {
      buf.put(' ');
      buf.put_uint(std::uint64_t{v} + 1);
    }
    if (d) {
      buf.put(' ');
      buf.put_uint(std::uint64_t{*d} + 1);
    }
    buf.put('\n');
  };
  if (triangles > 0) {
    buf.put("2 1 2 ");
    buf.put_uint(triangles);
    buf.put('\n');
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      const std::uint32_t d = mesh.face_degree(f);
      if (d == 4) continue;
      const std::uint32_t* v = mesh.face_begin(f);
      for (std::uint32_t k = 1; k + 1 < d; ++k) element(v[0], v[k], v[k + 1], nullptr);
    }
  }
  if (quads > 0) {
    buf.put("2 1 3 ");
    buf.put_uint(quads);
    buf.put('\n');
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      if (mesh.face_degree(f) != 4) continue;
      const std::uint32_t* v = mesh.face_begin(f);
      element(v[0], v[1], v[2], v + 3);
    }
  }
  buf.put("$EndElements\n");
  buf.flush();
}

}  // namespace dcquad::io_detail
