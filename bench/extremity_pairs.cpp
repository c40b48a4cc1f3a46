// Benchmark of extremity pairs against the automatic feature pairs, measured from what the CLI
// writes: for each pair of models, `spheremorph-cli morph A B --features auto` (today's automatic
// pairs), then `--features none --landmarks` with the pairs of pairExtremities() written as vertex
// lists. Prints the pairs found and each run's map distortion (mean, p95; METRICS.md) and flipped
// faces at t = 0.25 / 0.5 / 0.75 (in %).
//   bench_extremity_pairs [--cache DIR] [A.off B.off ...]
#include "bench/cli_morph.h"
#include "core/features/extremity_pairs.h"
#include "core/io/load_mesh.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace spheremorph::core;
using spheremorph::bench::runCliMorph;
using spheremorph::bench::samplePath;

namespace {

void row(const std::string& label, const char* pairs, int count, const Json& r) {
  if (r.is_null()) return;
  const Json& d = r.at("map_distortion");
  const Json& q = r.at("frames_quality");
  std::printf("%-22s %-10s %5d %7.2f %7.1f", label.c_str(), pairs, count, d.at("mean").get<double>(), d.at("p95").get<double>());
  for (int k = 1; k <= 3; ++k) std::printf(" %7.2f", 100 * q.at(k).at("flipped").get<double>());
  std::printf("\n");
  std::fflush(stdout);
}

// Writes the pairs' A and B vertices as two index lists; returns the --landmarks flag.
std::string writeLandmarks(const FeaturePairs& pairs, const std::string& dir) {
  std::ofstream la(dir + "/a.txt"), lb(dir + "/b.txt");
  for (const FeaturePair& p : pairs.pairs) la << p.a << "\n", lb << p.b << "\n";
  return "--landmarks '" + dir + "/a.txt' '" + dir + "/b.txt'";
}

} // namespace

int main(int argc, char** argv) {
  std::string cache = "/tmp/spheremorph-bench-cache";
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cache") && i + 1 < argc) cache = argv[++i];
    else names.push_back(argv[i]);
  }
  if (names.empty())
    names = {"cow.off", "bull.off", "camel.off", "bear_bis.off", "dino.off", "bull.off", "cow.off", "triceratops.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_extremity_pairs: give models in pairs\n");
    return 1;
  }
  const std::string out = "/tmp/spheremorph-bench-extremities";
  std::filesystem::create_directories(out);
  std::printf("extremity pairs against the automatic feature pairs (spheremorph-cli morph --frames 5; flipped in %%)\n");
  std::printf("%-22s %-10s %5s %7s %7s %7s %7s %7s\n", "pair", "pairs", "count", "dist", "p95", "flip.25", "flip.5", "flip.75");
  for (std::size_t i = 0; i + 1 < names.size(); i += 2) {
    const std::string label = names[i].substr(0, names[i].find('.')) + "->" + names[i + 1].substr(0, names[i + 1].find('.'));
    const Mesh a = loadMesh(samplePath(names[i])).mesh, b = loadMesh(samplePath(names[i + 1])).mesh;
    const Extremities ea = findExtremities(a), eb = findExtremities(b);
    const FeaturePairs pairs = pairExtremities(a, ea, b, eb);
    std::printf("%-22s tips %zu and %zu, %zu paired\n", label.c_str(), ea.vertices.size(), eb.vertices.size(), pairs.pairs.size());
    double wall = 0;
    const Json automatic = runCliMorph(names[i], names[i + 1], "--features auto --cache '" + cache + "'", out, wall);
    row(label, "automatic", automatic.is_null() ? 0 : automatic.at("features_report").at("pairs").at("enabled").get<int>(), automatic);
    const std::string flags = "--features none " + writeLandmarks(pairs, out) + " --cache '" + cache + "'";
    row(label, "extremity", static_cast<int>(pairs.pairs.size()), runCliMorph(names[i], names[i + 1], flags, out, wall));
  }
  return 0;
}
