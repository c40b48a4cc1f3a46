// libFuzzer target: the text readers that take user files besides meshes — feature pairs (CSV),
// MeshLab picked points (.pp), landmark index lists, JSON (reports) and project files.
// The first byte picks the reader ('0'..'4' in the seeds), the rest is the file's text.
#include "core/common/json.h"
#include "core/common/status.h"
#include "core/features/feature_pairs.h"
#include "core/io/project_file.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace spheremorph::core;
  try {
    switch (static_cast<unsigned>(data[0] - '0') % 5) {
    case 0: (void)parsePairsCsv(text, "fuzz.csv", 100, 100); break;
    case 1: (void)parsePickedPoints(text, "fuzz.pp"); break;
    case 2: (void)parseLandmarkIndices(text, "fuzz.txt", 100); break;
    case 3: (void)parseJson(text); break;
    default: {
      // A project that decodes must encode and decode to the same project.
      const ProjectFile p = decodeProject(text, "fuzz.smproj");
      if (!(decodeProject(encodeProject(p), "again.smproj") == p)) __builtin_trap();
      break;
    }
    }
  } catch (const Error&) {
  }
  return 0;
}
