#include "core/features/region_matching.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>

namespace spheremorph::core {

double regionDistance(const Eigen::Vector3d& ci, double areaI, const Eigen::Vector3d& cj, double areaJ) {
  const double lo = std::max(std::min(areaI, areaJ), 1e-12);
  return (ci - cj).norm() * std::max(areaI, areaJ) / lo;
}

namespace {

// Mean geodesic length of the edges at each node, scaled by the graph's diagonal.
std::vector<double> meanIncident(const RegionGraph& g) {
  std::vector<double> sum(g.nodes.size(), 0.0);
  std::vector<int> count(g.nodes.size(), 0);
  for (const RegionEdge& e : g.edges) {
    sum[e.a] += e.geodesic;
    sum[e.b] += e.geodesic;
    ++count[e.a];
    ++count[e.b];
  }
  const double unit = g.diagonal > 0 ? g.diagonal : 1.0;
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = count[i] ? sum[i] / count[i] / unit : 0.0;
  return sum;
}

} // namespace

RegionMatching computeRegionMatching(const RegionGraph& a, const RegionGraph& b, const Eigen::Matrix4d& bToA,
                                     const Eigen::MatrixXd& overlap, const RegionMatchOptions& options) {
  RegionMatching m;
  const int na = static_cast<int>(a.nodes.size()), nb = static_cast<int>(b.nodes.size());
  m.matchOfB.assign(nb, -1);
  m.cost.assign(nb, 0.0);
  const double unit = a.diagonal > 0 ? a.diagonal : 1.0;
  const bool useOverlap = overlap.rows() == nb && overlap.cols() == na;
  const std::vector<double> edgeA = meanIncident(a), edgeB = meanIncident(b);
  for (int j = 0; j < nb; ++j) {
    const Eigen::Vector3d cb = (bToA * b.nodes[j].centroid.homogeneous()).head<3>();
    double best = 0;
    for (int i = 0; i < na; ++i) {
      if (useOverlap && overlap(j, i) < options.minOverlap) continue;
      const double d = regionDistance(a.nodes[i].centroid, a.nodes[i].areaFraction, cb, b.nodes[j].areaFraction) / unit;
      if (!useOverlap && d > options.maxDistance) continue;
      const double structural = options.degreeWeight * std::abs(a.nodes[i].degree - b.nodes[j].degree) +
                                options.edgeWeight * std::abs(edgeA[i] - edgeB[j]);
      // Structure first; eq. 3.1 breaks ties and favours regions of equal area.
      const double cost = structural + d;
      if (m.matchOfB[j] < 0 || cost < best) {
        best = cost;
        m.matchOfB[j] = i;
      }
    }
    if (m.matchOfB[j] >= 0) {
      m.cost[j] = best;
      m.matchedAreaB += b.nodes[j].areaFraction;
    } else {
      ++m.unmatchedB;
    }
  }
  std::set<int> used(m.matchOfB.begin(), m.matchOfB.end());
  used.erase(-1);
  m.unmatchedA = na - static_cast<int>(used.size());
  return m;
}

} // namespace spheremorph::core
