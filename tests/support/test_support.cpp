#include "test_support.h"

#include "core/io/load_mesh.h"

#include <cstdlib>
#include <filesystem>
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

std::string makeTempDir(const std::string& prefix) {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

} // namespace spheremorph::test
