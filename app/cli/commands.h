#pragma once
// The subcommands of spheremorph-cli; each returns the process exit code.
#include <string>
#include <vector>

namespace spheremorph::cli {

// Exit codes shared by every subcommand (stable contract, see README).
enum ExitCode : int { kOk = 0, kUsage = 1, kBadInput = 2, kFailed = 3, kCancelled = 4 };

// Marks that an allocation failed: main() then ends the process without running library
// destructors (OpenBLAS's waits forever for a thread that could not get its buffer).
void markOutOfMemory();
// Whether markOutOfMemory() was called.
bool outOfMemoryMarked();

// A subcommand: name, one-line summary, entry point taking the arguments after the name.
struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

// `info MESH [--repair] [--json FILE]`: the validation report.
int runInfo(const std::vector<std::string>& args);

// `features MESH [--json FILE] [-o REGIONS.ply]`: feature regions and points of one mesh.
int runFeatures(const std::vector<std::string>& args);

// `spheremap MESH -o OUT [--init ..] [--solver ..] [--epsilon E] [--json FILE]`: fold-free spherical map.
int runSpheremap(const std::vector<std::string>& args);

// `morph A B --frames N --out DIR [--format ..] [--features auto|none|PAIRS.csv] [--landmarks A B]
// [--epsilon-deg E] [--json FILE]`: the morph, plain or feature-based.
int runMorph(const std::vector<std::string>& args);

} // namespace spheremorph::cli
