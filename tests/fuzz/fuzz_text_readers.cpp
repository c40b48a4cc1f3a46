// libFuzzer target: the text readers that take user files besides meshes — feature pairs (CSV),
// MeshLab picked points (.pp), landmark index lists, and JSON (reports and projects).
#include "core/common/json.h"
#include "core/common/status.h"
#include "core/features/feature_pairs.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using namespace spheremorph::core;
  try {
    switch (data[0] % 4) {
    case 0: (void)parsePairsCsv(text, "fuzz.csv", 100, 100); break;
    case 1: (void)parsePickedPoints(text, "fuzz.pp"); break;
    case 2: (void)parseLandmarkIndices(text, "fuzz.txt", 100); break;
    default: (void)Json::parse(text); break;
    }
  } catch (const Error&) {
  }
  return 0;
}
