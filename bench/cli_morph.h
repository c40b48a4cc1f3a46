#pragma once
// Shared by the benchmarks that measure what `spheremorph-cli morph` writes: run it, read its report.
#include "core/common/json.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace spheremorph::bench {

// A sample mesh's path (a name without '/' is looked up in the sample folder).
inline std::string samplePath(const std::string& n) {
  return n.find('/') != std::string::npos ? n : std::string(SPHEREMORPH_DATA_DIR) + "/" + n;
}

// Runs `spheremorph-cli morph A B --frames 5 <flags> --out OUT --json OUT/report.json`; returns the
// report, or null (with a line saying why) when the CLI failed. `wall` receives its wall time.
inline core::Json runCliMorph(const std::string& a, const std::string& b, const std::string& flags, const std::string& out,
                              double& wall) {
  const std::string json = out + "/report.json";
  const std::string cmd = std::string(SPHEREMORPH_CLI) + " morph '" + samplePath(a) + "' '" + samplePath(b) +
                          "' --frames 5 " + flags + " --out '" + out + "' --json '" + json + "' > /dev/null";
  const auto start = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rc != 0) {
    std::printf("%s + %s (%s): the CLI failed (exit status %d)\n", a.c_str(), b.c_str(), flags.c_str(), rc);
    return core::Json();
  }
  std::ifstream in(json);
  std::stringstream s;
  s << in.rdbuf();
  return core::Json::parse(s.str());
}

} // namespace spheremorph::bench
