#include "test_support.h"

#include "core/io/load_mesh.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <random>

namespace spheremorph::test {

std::string samplePath(const std::string& name) {
  if (const char* dir = std::getenv("SPHEREMORPH_DATA_DIR")) return std::string(dir) + "/" + name;
  return std::string(SPHEREMORPH_DATA_DIR) + "/" + name;
}

core::Mesh loadSample(const std::string& name) { return core::loadMesh(samplePath(name)).mesh; }

std::vector<std::string> closedGenus0Samples() {
  return {"cactus.off", "hand.off", "blobby.off", "triceratops.off", "cow.off", "dino.off",
          "homer.off",  "bull.off", "camel.off",  "bear.off",        "man.off", "diplodocus.off",
          "armadillo.off", "bunny00.off"};
}

namespace {

// The folders made by makeTempDir, removed when the test process exits (frames of a large merge
// run to tens of MB each); SPHEREMORPH_KEEP_TEST_FILES=1 keeps them for a look after a failure.
struct TempDirs {
  std::mutex mutex;
  std::vector<std::filesystem::path> dirs;
  ~TempDirs() {
    if (const char* keep = std::getenv("SPHEREMORPH_KEEP_TEST_FILES"); keep && std::string(keep) == "1") return;
    std::error_code ignored;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
  }
};

TempDirs& tempDirs() {
  static TempDirs dirs;
  return dirs;
}

} // namespace

std::string makeTempDir(const std::string& prefix) {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  TempDirs& registry = tempDirs();
  const std::lock_guard lock(registry.mutex);
  registry.dirs.push_back(dir);
  return dir.string();
}

} // namespace spheremorph::test
