#pragma once
// What a format reader hands to loadMesh(): vertices and polygons before triangulation/checks.
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// Raw polygons as read from a file; loadMesh() validates indices and triangulates.
struct PolygonSoup {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::vector<long long>> polygons;  // vertex indices as written (may be invalid)
  std::vector<Eigen::Vector3d> normals;          // per vertex, or empty
  std::vector<Eigen::Vector2d> uvs;              // per vertex, or empty
  std::vector<int> polygonMaterial;              // per polygon, or empty
  std::vector<Material> materials;
  std::vector<std::string> notes;
};

// Our own readers for OFF, PLY, VRML and OBJ, instead of Assimp for all of them: Assimp renumbers
// the vertices. Read through readWithAssimp, no vertex of cow.off, bunny00.off or man.off keeps
// its index (and on cow two vertices at one position become one). Pair files, landmarks, the
// sphere-map cache and a_vertex_to_merged all name vertices by the index they have in the file,
// so these formats keep it. Their messages also say what is wrong where ("the
// file is truncated in the face list (header says 5804 faces, found 12)", "vertex 7 does not have
// three numeric coordinates", OBJ: "line 12: ...").

// Reads an OFF/COFF/NOFF file. Throws Error(BadInput) with a message naming the problem.
PolygonSoup readOff(const std::string& path);
// Reads an ASCII or binary (little/big endian) PLY file with vertex and face elements.
PolygonSoup readPly(const std::string& path);
// Reads the IndexedFaceSet geometry of a VRML 1.0/2.0 (.wrl) file.
PolygonSoup readVrml(const std::string& path);
// Reads a Wavefront OBJ file with its MTL materials, keeping the file's vertex order.
PolygonSoup readObj(const std::string& path);
// Reads any format Assimp knows (OBJ+MTL, 3DS, STL, glTF/GLB, ...).
PolygonSoup readWithAssimp(const std::string& path, bool weldSeams);

// The whole file as bytes; throws Error(BadInput) if it is missing, a folder or unreadable.
std::string readFileBytes(const std::string& path);

} // namespace spheremorph::core
