// Benchmark of the spherical mapping stage (issue 3): maps the 14 closed genus-0 CGAL sample
// meshes and prints faces, initial map and time, solver sweeps and time, whether Ipopt reported
// convergence (always "yes" for the tailored solver), total time, the exact certificate, the
// area-ratio percentiles and their quotient p99/p1 (issue 3's target: at most 100 on every mesh).
// Usage: bench_spheremap [--init laplace|thermal|progressive] [--solver tailored|ipopt|brechbuhler|none]
//                        [--threads N] [--json FILE] [MESH ...]   (names like cow, or paths)
// A mesh written NAME@N is first refined by N steps of Loop subdivision (4^N times the faces), as
// issue 17 asks for its large test meshes (bunny00@2: 1.2M faces). peak_mb is the process's peak
// resident memory so far: run one large mesh per process (scripts/bench-spheremap-sizes).
// gap_s is the longest time between two of the stage's cancel polls, from its call to its return
// (issue 17: a cancel within 0.5 s at every level).
#include "core/common/json.h"
#include "core/common/memory.h"
#include "core/io/load_mesh.h"
#include "core/mesh/subdivision.h"
#include "core/sphere/sphere_map.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

using namespace spheremorph::core;

namespace {

// Meters the longest time between the cancel polls of a stage (from any thread), never cancels.
class PollGap : public Progress {
public:
  [[nodiscard]] bool cancelled() const override {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    longest_ = std::max(longest_, std::chrono::duration<double>(now - last_).count());
    last_ = now;
    return false;
  }
  // The longest gap so far, counting the one from the last poll to now.
  double longest() const {
    cancelled();
    return longest_;
  }

private:
  mutable std::mutex mutex_;
  mutable std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  mutable double longest_ = 0;
};

} // namespace

int main(int argc, char** argv) {
  SphereMapOptions options;
  std::vector<std::string> meshes;
  std::string jsonPath;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--init") {
      if (!parseInitialMapMethod(value(), options.init)) return 1;
    } else if (a == "--solver") {
      if (!parseSphereSolver(value(), options.solver)) return 1;
    } else if (a == "--threads") {
      options.threads = std::stoi(value());
    } else if (a == "--max-iterations") {
      options.maxIterations = std::stoi(value());
    } else if (a == "--json") {
      jsonPath = value();
    } else {
      meshes.push_back(a);
    }
  }
  if (meshes.empty())
    meshes = {"cactus", "hand", "blobby", "triceratops", "cow", "dino", "homer", "bull", "camel", "bear", "man",
              "diplodocus", "armadillo", "bunny00"};
  std::printf("%-12s %7s %-12s %8s %6s %4s %8s %8s %8s %6s %7s %4s %4s %9s %8s %8s %7s %10s %7s %6s\n", "mesh", "faces",
              "init", "init_s", "sweeps", "conv", "opt_s", "total_s", "cpu_s", "us/f", "flipped", "deg", "fb", "min_det",
              "ratio_p1", "ratio_p99", "p99/p1", "objective", "peak_mb", "gap_s");
  double total = 0, totalCpu = 0;
  int valid = 0;
  Json all = Json::array();
  for (const auto& spec : meshes) {
    const auto at = spec.rfind('@');
    const std::string m = at == std::string::npos ? spec : spec.substr(0, at);
    const int subdivisions = at == std::string::npos ? 0 : std::stoi(spec.substr(at + 1));
    std::string path = m;
    if (path.find('/') == std::string::npos) path = std::string(SPHEREMORPH_DATA_DIR) + "/" + m + (m.find('.') == std::string::npos ? ".off" : "");
    Mesh mesh;
    try {
      mesh = loadMesh(path).mesh;
    } catch (const std::exception& e) {
      std::printf("%-12s load failed: %s\n", m.c_str(), e.what());
      continue;
    }
    if (mesh.name.empty()) mesh.name = m;
    if (subdivisions > 0) mesh = loopSubdivision(mesh, subdivisions);
    const std::clock_t c0 = std::clock();
    PollGap polls;
    const SphereMapResult r = computeSphereMap(mesh, options, polls);
    const double gap = polls.longest();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    total += r.totalSeconds;
    totalCpu += cpu;
    const bool ok = r.status == Status::Ok && r.flipped == 0 && r.degenerate == 0;
    valid += ok ? 1 : 0;
    const double spread = r.areaRatioP01 > 0 ? r.areaRatioP99 / r.areaRatioP01 : 0.0;
    const double peak = peakResidentMegabytes();
    std::printf("%-12s %7d %-12s %8.2f %6d %4s %8.2f %8.2f %8.2f %6.1f %7d %4d %4s %9.2e %8.3f %8.3f %7.1f %10.3f %7.0f %6.3f%s\n",
                spec.c_str(), mesh.faceCount(), initialMapName(r.initUsed), r.initSeconds, r.iterations,
                r.converged ? "yes" : "no", r.optimizeSeconds, r.totalSeconds, cpu,
                1e6 * r.totalSeconds / std::max(1, mesh.faceCount()), r.flipped, r.degenerate,
                r.fallbackUsed ? "yes" : "no", r.minDet, r.areaRatioP01, r.areaRatioP99, spread, r.objective, peak, gap,
                ok ? "" : ("  FAILED: " + r.message).c_str());
    std::fflush(stdout);
    Json j = sphereMapReportJson(r, mesh);
    j["mesh"] = spec;
    j["cpu_seconds"] = cpu;
    j["peak_memory_mb"] = peak;
    j["longest_poll_gap_seconds"] = gap;
    all.push_back(std::move(j));
  }
  std::printf("total %.2f s wall (%.2f s CPU), %d of %zu certified fold-free\n", total, totalCpu, valid, meshes.size());
  if (!jsonPath.empty()) std::ofstream(jsonPath) << jsonText(all);
  return valid == static_cast<int>(meshes.size()) ? 0 : 3;
}
