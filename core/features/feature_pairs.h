#pragma once
// Feature point pairs as data (thesis §3.2.3–3.2.4): what the feature optimisation honours, what
// the GUI edits, and the landmark files they are read from and written to.
#include "core/mesh/mesh.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace spheremorph::core {

// Where a pair came from: the automatic matcher or the user (a file or the GUI).
enum class PairOrigin { Auto, Manual };

// One pair: vertex `a` of model A corresponds to vertex `b` of model B.
struct FeaturePair {
  int a = -1;
  int b = -1;
  PairOrigin origin = PairOrigin::Manual;
  bool enabled = true;   // disabled pairs are kept (for the GUI) but not optimised
  std::string name;      // optional label (landmark name), may be empty
  bool operator==(const FeaturePair&) const = default;
};

// How the automatic pairs are found.
enum class AutoPairMethod {
  Extremities,    // the models' extremities, by geodesic agreement and handedness (extremity_pairs.h; default)
  FeaturePoints,  // the thesis's feature points inside matched regions, nearest after alignment (§3.2.3)
};

// "extremities" / "feature-points".
const char* autoPairMethodName(AutoPairMethod method);
// Parses such a name; false for anything else (method unchanged).
bool parseAutoPairMethod(const std::string& name, AutoPairMethod& method);

// An ordered list of pairs.
struct FeaturePairs {
  std::vector<FeaturePair> pairs;
  // Number of enabled pairs.
  [[nodiscard]] int enabledCount() const;
  bool operator==(const FeaturePairs&) const = default;
};

// "auto" / "manual".
const char* pairOriginName(PairOrigin origin);

// CSV text "a_vertex,b_vertex,name,origin,enabled" (a header line, then one pair per line; names
// containing commas or quotes are quoted).
std::string pairsToCsv(const FeaturePairs& pairs);
// Writes pairsToCsv() to `path` (atomically). Throws Error(Failed) when it cannot be written.
void writePairsCsv(const FeaturePairs& pairs, const std::string& path);
// Parses CSV pairs: per line `a_vertex,b_vertex[,name[,origin[,enabled]]]`; '#' comments, blank
// lines and a header line (a first line whose first two fields begin with a letter) are skipped;
// pairs default to manual and enabled. Vertex indices are checked against vertexCountA /
// vertexCountB (pass -1 to skip). Throws
// Error(BadInput, "<file>:line N: ...") for anything malformed.
FeaturePairs parsePairsCsv(const std::string& text, const std::string& fileName, int vertexCountA = -1,
                           int vertexCountB = -1);
// Reads a CSV pairs file (see parsePairsCsv()).
FeaturePairs readPairsCsv(const std::string& path, int vertexCountA = -1, int vertexCountB = -1);

// A landmark of a MeshLab picked-points file: `<point x=".." y=".." z=".." name=".." active="1"/>`.
struct PickedPoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool active = true;
  int line = 0;  // line in the file (for messages)
};
// Parses the text of a MeshLab .pp file. Throws Error(BadInput, "<file>:line N: ...").
std::vector<PickedPoint> parsePickedPoints(const std::string& text, const std::string& fileName);
// Reads a MeshLab .pp file.
std::vector<PickedPoint> readPickedPoints(const std::string& path);
// Pairs two picked-point sets by name; each point snaps to its mesh's nearest vertex. Points
// without a partner of the same name are skipped; inactive points give disabled pairs.
FeaturePairs pairPickedPoints(const std::vector<PickedPoint>& a, const Mesh& meshA,
                              const std::vector<PickedPoint>& b, const Mesh& meshB);

// Parses a plain landmark list: one vertex index per line, optionally written `lk N`; '#'
// comments and blank lines are skipped. Throws Error(BadInput, "<file>:line N: ...").
std::vector<int> parseLandmarkIndices(const std::string& text, const std::string& fileName, int vertexCount = -1);
// Reads a plain landmark list.
std::vector<int> readLandmarkIndices(const std::string& path, int vertexCount = -1);

// Reads one landmark file per model (MeshLab .pp by extension, otherwise an index list) and pairs
// them (by name for .pp, by order for lists). Pairs are manual. Throws Error(BadInput) for
// malformed files or lists of different lengths.
FeaturePairs importLandmarks(const std::string& fileA, const Mesh& meshA, const std::string& fileB, const Mesh& meshB);

// Nearest vertex of `mesh` to `p` (brute force).
int nearestVertex(const Mesh& mesh, const Eigen::Vector3d& p);

} // namespace spheremorph::core
