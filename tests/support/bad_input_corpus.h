#pragma once
// The hostile-input corpus (issue 7): every case is generated here, never downloaded, with the
// exact outcome the CLI must give. The GUI loader test walks the same list.
#include <string>
#include <vector>

namespace spheremorph::test {

// One corpus file and what `spheremorph-cli info FILE [extra args]` must do with it.
struct BadInputCase {
  std::string name;                 // short id, also the file's stem
  std::string path;                 // absolute path of the written file or folder
  std::vector<std::string> extraArgs;  // e.g. {"--repair"}
  int exitCode = 2;                 // 0: accepted (after the announced repair, if any)
  std::string expect;               // a phrase the output must contain (the named error or repair)
  bool unreadable = false;          // made unreadable with chmod 000 (needs a non-root reader)
};

// Writes every case into `dir` and returns them (at least 30, across OFF, PLY, OBJ, STL, VRML,
// glTF and 3DS).
std::vector<BadInputCase> writeBadInputCorpus(const std::string& dir);

} // namespace spheremorph::test
