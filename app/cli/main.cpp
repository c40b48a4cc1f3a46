// spheremorph-cli: the headless tool. Dispatches to one subcommand per file in app/cli/.
#include "app/cli/commands.h"

#include "core/common/status.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iterator>
#include <new>

using namespace spheremorph::cli;

namespace {
bool gOutOfMemory = false;
} // namespace

void spheremorph::cli::markOutOfMemory() { gOutOfMemory = true; }
bool spheremorph::cli::outOfMemoryMarked() { return gOutOfMemory; }

namespace {

// Add new subcommands here (one entry each).
const Command kCommands[] = {
    {"info", "validate a mesh and print its report (optionally repaired)", runInfo},
    {"spheremap", "map a closed genus-0 mesh onto the unit sphere without fold-overs", runSpheremap},
    {"features", "detect feature regions and feature points of a mesh (regions as colours)", runFeatures},
    {"morph", "morph model A into model B and write the frames (or a glTF morph)", runMorph},
};

void printUsage(std::FILE* out) {
  std::fprintf(out, "usage: spheremorph-cli COMMAND [OPTIONS]\n\ncommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\nRun 'spheremorph-cli COMMAND --help' for a command's options.\n"
                    "Exit codes: 0 ok, 1 usage, 2 bad input, 3 computation failed, 4 cancelled.\n");
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return kUsage;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    printUsage(stdout);
    return kOk;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    std::vector<std::string> args(argv + 2, argv + argc);
    int code = kFailed;
    try {
      code = c.run(args);
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "spheremorph-cli %s: %s\n", c.name, spheremorph::core::outOfMemoryMessage("the command").c_str());
      spheremorph::cli::markOutOfMemory();
    } catch (const spheremorph::core::Error& e) {
      std::fprintf(stderr, "spheremorph-cli %s: %s\n", c.name, e.what());
      code = static_cast<int>(e.status());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "spheremorph-cli %s: internal error: %s\n", c.name, e.what());
    }
    if (spheremorph::cli::outOfMemoryMarked()) {
      std::fflush(nullptr);
      std::_Exit(code);
    }
    return code;
  }
  std::fprintf(stderr, "spheremorph-cli: unknown command '%s'\n\n", argv[1]);
  printUsage(stderr);
  return kUsage;
}
