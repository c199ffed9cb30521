#pragma once
// The splitmix64 finaliser: a bijective 64-bit mixer (hash keys of quantised positions, content
// hashes). Pure.

#include <cstdint>

namespace dcquad {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

}  // namespace dcquad
