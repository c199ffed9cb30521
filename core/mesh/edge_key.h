#pragma once
// An undirected edge (a, b) of an indexed mesh as one 64-bit key, for hash maps of edges: the
// smaller vertex index in the high 32 bits, the larger in the low ones.

#include <algorithm>
#include <cstdint>

namespace dcquad {

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

}  // namespace dcquad
