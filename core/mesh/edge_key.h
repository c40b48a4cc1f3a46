#pragma once
// One 64-bit key per mesh edge, for hash maps keyed by edges (vertex indices are >= 0 and < 2^32).
#include <algorithm>
#include <cstdint>

namespace spheremorph::core {

// Key of the directed edge a -> b: a in the high 32 bits, b in the low ones.
constexpr std::uint64_t directedEdgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// Key of the undirected edge {a, b}: the directed key of (min, max).
constexpr std::uint64_t undirectedEdgeKey(int a, int b) { return directedEdgeKey(std::min(a, b), std::max(a, b)); }

// The first vertex of a key (a of directedEdgeKey(a, b)).
constexpr int edgeKeyFirst(std::uint64_t key) { return static_cast<int>(key >> 32); }

// The second vertex of a key (b of directedEdgeKey(a, b)).
constexpr int edgeKeySecond(std::uint64_t key) { return static_cast<int>(key & 0xffffffffu); }

} // namespace spheremorph::core
