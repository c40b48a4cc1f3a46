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

// A fresh empty temporary folder for one test, removed with its files when the process exits
// (kept when SPHEREMORPH_KEEP_TEST_FILES=1).
std::string makeTempDir(const std::string& prefix);

// The 0.5 s cancel bound is asserted in the release build. Under ASan + UBSan every memory access
// is checked (several times slower) and a process ends with a leak scan, so there the sanitizer run
// measures the instrumentation, not the poll gaps: the latency is printed and everything else
// (Cancelled, exit code, whole files only) is asserted.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
constexpr bool kCancelLatencyAsserted = !kAddressSanitizer;

// The same policy for every other timing bound a test asserts (event-loop gaps, frame times).
constexpr bool kTimingBoundsAsserted = kCancelLatencyAsserted;

// False when `seconds` misses the 0.5 s cancel bound in a build where it is asserted.
inline bool withinCancelBound(double seconds) { return !kCancelLatencyAsserted || seconds < 0.5; }

} // namespace spheremorph::test
