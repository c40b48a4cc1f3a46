#pragma once
// The parts of a morph that turn over on the rigid path (issue 14): connected patches of merged
// faces whose lifted rotation exceeds half a turn. Their in-betweens face away from both ends
// (METRICS.md counts them as flipped) although the path follows the map: where the two poses
// differ by that much (cow -> bull: the bull's tail raised and curled) or the map twists a limb.
#include "core/merge/merged_mesh.h"
#include "core/mesh/connectivity.h"

#include <vector>

namespace spheremorph::core {

// One patch turned over half a turn.
struct TurnedPatch {
  double area = 0;                  // share of A's total area
  int faces = 0;
  double maxTurnDeg = 0;            // its largest face rotation (180–360°)
  Eigen::Vector3d centroidA = Eigen::Vector3d::Zero();  // area-weighted centre on A
  Eigen::Vector3d centroidB = Eigen::Vector3d::Zero();  // ... and where that part lies on B
};

// The share of A's area from which a turned part is worth a note to the user (CLI, status bar).
constexpr double kNotableTurnedArea = 5e-3;

// The patches of faces with turn > π, connected across edges, of at least minArea of A's area,
// largest first. conn: the merged faces' connectivity; turn: #M rotation angles
// (MorphPath::turnAngles()); areaA: #M face areas on A.
std::vector<TurnedPatch> turnedOverPatches(const MergedMesh& merged, const Connectivity& conn, const Eigen::VectorXd& turn,
                                           const Eigen::VectorXd& areaA, double minArea);

} // namespace spheremorph::core
