#include "core/hex/io_msh_volume.h"

#include <fstream>

#include "core/error.h"
#include "core/mesh/io_formats.h"

namespace dcquad {

void write_volume_msh(std::ostream& out, const VolumeMesh& mesh) {
  const std::size_t nv = mesh.points.size();
  constexpr ElementType kOrder[] = {ElementType::kTetrahedron, ElementType::kHexahedron, ElementType::kPrism,
                                    ElementType::kPyramid};
  std::size_t count[kElementTypeCount] = {};
  for (const VolumeElement& e : mesh.elements) {
    for (int i = 0; i < corner_count(e.type); ++i)
      if (e.v[static_cast<std::size_t>(i)] >= nv)
        throw Error(ErrorKind::kInvalidInput, "cannot write MSH: element corner out of range");
    ++count[static_cast<int>(e.type)];
  }
  io_detail::OutBuffer buf(out);
  io_detail::put_msh_preamble(buf, mesh.points, 3);
  buf.put("$Elements\n");
  std::size_t blocks = 0;
  for (std::size_t c : count) blocks += c > 0 ? 1 : 0;
  const std::size_t ne = mesh.elements.size();
  buf.put_uint(blocks);
  buf.put(' ');
  buf.put_uint(ne);
  buf.put(ne > 0 ? " 1 " : " 0 ");
  buf.put_uint(ne);
  buf.put('\n');
  std::uint64_t tag = 1;
  for (ElementType type : kOrder) {
    if (count[static_cast<int>(type)] == 0) continue;
    buf.put("3 1 ");
    buf.put_uint(static_cast<std::uint64_t>(gmsh_element_type(type)));
    buf.put(' ');
    buf.put_uint(count[static_cast<int>(type)]);
    buf.put('\n');
    for (const VolumeElement& e : mesh.elements) {
      if (e.type != type) continue;
      buf.put_uint(tag++);
      for (int i = 0; i < corner_count(type); ++i) {
        buf.put(' ');
        buf.put_uint(std::uint64_t{e.v[static_cast<std::size_t>(i)]} + 1);
      }
      buf.put('\n');
    }
  }
  buf.put("$EndElements\n");
  buf.flush();
}

void write_volume_msh(const std::string& path, const VolumeMesh& mesh) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorKind::kIo, "cannot open " + path + " for writing");
  write_volume_msh(out, mesh);
  out.close();
  if (!out) throw Error(ErrorKind::kIo, "cannot write " + path);
}

}  // namespace dcquad
