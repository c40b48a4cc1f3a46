#include "core/mesh/primitives.h"

#include <cmath>
#include <map>
#include <set>

namespace spheremorph::core {

namespace {
Mesh fromLists(const std::vector<Eigen::Vector3d>& verts, const std::vector<std::array<int, 3>>& faces) {
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(verts.size()), 3);
  for (std::size_t i = 0; i < verts.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = verts[i];
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    m.F.row(static_cast<Eigen::Index>(i)) << faces[i][0], faces[i][1], faces[i][2];
  return m;
}
} // namespace

Mesh makeTetrahedron() {
  const double s = 1.0 / std::sqrt(3.0);
  return fromLists({{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}},
                   {{{0, 1, 2}}, {{0, 3, 1}}, {{0, 2, 3}}, {{1, 3, 2}}});
}

Mesh makeOctahedron() {
  return fromLists({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                   {{{0, 2, 4}}, {{2, 1, 4}}, {{1, 3, 4}}, {{3, 0, 4}},
                    {{2, 0, 5}}, {{1, 2, 5}}, {{3, 1, 5}}, {{0, 3, 5}}});
}

Mesh makeIcosphere(int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {
      {{0, 11, 5}}, {{0, 5, 1}}, {{0, 1, 7}}, {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
      {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}}, {{3, 9, 4}}, {{3, 4, 2}}, {{3, 2, 6}}, {{3, 6, 8}},
      {{3, 8, 9}}, {{4, 9, 5}}, {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}}, {{9, 8, 1}}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> g;
    g.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({{tri[0], a, c}});
      g.push_back({{tri[1], b, a}});
      g.push_back({{tri[2], c, b}});
      g.push_back({{a, b, c}});
    }
    f.swap(g);
  }
  return fromLists(v, f);
}

Mesh makeVoxelSurface(const std::vector<std::array<int, 3>>& cells, int subdivisions) {
  const int n = std::max(1, subdivisions);
  std::set<std::array<int, 3>> occupied(cells.begin(), cells.end());
  std::map<std::array<long long, 3>, int> index;  // grid point (in 1/n units) -> vertex
  std::vector<Eigen::Vector3d> verts;
  std::vector<std::array<int, 3>> faces;
  auto vertex = [&](const std::array<long long, 3>& g) {
    auto it = index.find(g);
    if (it != index.end()) return it->second;
    verts.emplace_back(double(g[0]) / n, double(g[1]) / n, double(g[2]) / n);
    const int id = static_cast<int>(verts.size()) - 1;
    index.emplace(g, id);
    return id;
  };
  for (const auto& c : cells) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        std::array<int, 3> nb = c;
        nb[axis] += side ? 1 : -1;
        if (occupied.count(nb)) continue;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) {
            auto corner = [&](int di, int dj) {
              std::array<long long, 3> g{};
              g[axis] = static_cast<long long>(c[axis] + side) * n;
              g[u] = static_cast<long long>(c[u]) * n + i + di;
              g[w] = static_cast<long long>(c[w]) * n + j + dj;
              return vertex(g);
            };
            const int a = corner(0, 0), b = corner(1, 0), cc = corner(1, 1), d = corner(0, 1);
            // (u, w, axis) is right-handed, so a→b→cc is ccw seen from +axis.
            if (side) {
              faces.push_back({{a, b, cc}});
              faces.push_back({{a, cc, d}});
            } else {
              faces.push_back({{a, cc, b}});
              faces.push_back({{a, d, cc}});
            }
          }
        }
      }
    }
  }
  return fromLists(verts, faces);
}

Mesh makeCShape(int subdivisions) {
  std::vector<std::array<int, 3>> cells;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(y == 1 && x >= 1)) cells.push_back({{x, y, 0}});
  return makeVoxelSurface(cells, subdivisions);
}

Mesh makeVoxelTorus(int subdivisions) {
  std::vector<std::array<int, 3>> cells;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(x == 1 && y == 1)) cells.push_back({{x, y, 0}});
  return makeVoxelSurface(cells, subdivisions);
}

} // namespace spheremorph::core
