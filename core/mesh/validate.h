#pragma once
// Validation of a mesh for morphing: is it a closed, oriented, manifold genus-0 surface?
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::core {

// What validateMesh() found. Counts refer to the mesh as given.
struct ValidationReport {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  int components = 0;            // connected components of the faces
  int boundaryEdges = 0;         // edges with exactly one face
  int boundaryLoops = 0;         // closed chains of boundary edges
  int nonManifoldEdges = 0;      // edges with three or more faces
  int nonManifoldVertices = 0;   // vertices whose faces form several fans
  int duplicateFaces = 0;        // faces with the same vertex set as an earlier face
  int degenerateFaces = 0;       // faces using a vertex twice or with (exactly) zero area
  int unreferencedVertices = 0;  // vertices no face uses
  int invalidCoordinates = 0;    // vertices with NaN or infinite coordinates
  bool consistentlyOriented = true;  // every interior edge is used once in each direction
  bool outward = true;           // enclosed signed volume is positive (closed meshes only)
  bool flat = false;             // encloses no volume (closed), or every vertex in one plane (open): no outside
  int euler = 0;                 // V - E + F over referenced vertices
  int genus = -1;                // for a closed orientable manifold with one component, else -1
  bool closed = false;
  bool manifold = false;
  bool genus0 = false;           // closed, manifold, oriented, one component, genus 0, valid numbers
  std::vector<std::string> problems;  // one plain sentence per problem, most serious first
};

// Checks the mesh and fills the report (never throws on bad geometry).
ValidationReport validateMesh(const Mesh& mesh);

// One-line reason why the mesh cannot be mapped to a sphere (not genus 0, inside out, or flat), or ""
// when it can.
std::string morphabilityProblem(const ValidationReport& report);

} // namespace spheremorph::core
