// libFuzzer target: loadMesh() + validateMesh() + repairMesh() (with and without keeping the
// largest component) on arbitrary bytes saved with extension FUZZ_EXT.
#include "core/common/status.h"
#include "core/io/load_mesh.h"
#include "core/mesh/repair.h"
#include "core/mesh/validate.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/dev/shm/spheremorph-fuzz-" + std::to_string(::getpid()) + "." FUZZ_EXT;
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const auto loaded = spheremorph::core::loadMesh(path);
    (void)spheremorph::core::validateMesh(loaded.mesh);
    for (const bool largest : {false, true}) {
      spheremorph::core::RepairOptions options;
      options.keepLargestComponent = largest;
      (void)spheremorph::core::repairMesh(loaded.mesh, options);
    }
  } catch (const spheremorph::core::Error&) {
    // A named error is the expected outcome for bad bytes.
  }
  return 0;
}
