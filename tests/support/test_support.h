#pragma once
// Shared helpers for the test executables: where the sample meshes are, loading them.
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace spheremorph::test {

// Absolute path of a CGAL sample mesh, e.g. samplePath("cow.off").
std::string samplePath(const std::string& name);

// Loads a CGAL sample mesh (throws core::Error if missing).
core::Mesh loadSample(const std::string& name);

// The closed genus-0 CGAL sample meshes used across tests (a few small and large ones).
std::vector<std::string> closedGenus0Samples();

// A fresh empty temporary folder for one test (removed by the OS eventually).
std::string makeTempDir(const std::string& prefix);

} // namespace spheremorph::test
