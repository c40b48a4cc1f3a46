// Time per step of the feature pipeline (thesis §3.2, Algorithm 4) on pairs of CGAL samples:
// concavity, regions, region graph, matching, alignment, feature points, pairing and the
// feature-constrained map of B, each stage called as the pipeline calls it. Every figure is the
// process CPU time (steadier than wall time on a shared machine), summed over both models where a
// step runs per model; the wall time of the whole pipeline is printed too. The two independent
// sphere maps the map step starts from are not part of the feature pipeline (the plain morph needs
// them as well) and are timed apart.
// usage: bench_features [--solver barrier|ipopt|both] [--no-map] [--stage-steps N] [--mu-end X] [--stall X] [A B ...]
//        (sample file names, in pairs; --stage-steps / --mu-end / --stall set the barrier path's settings;
//        --stall 0 follows the path down to mu-end, as before the stall rule)
#include "core/features/feature_correspondence.h"
#include "core/io/load_mesh.h"
#include "core/sphere/certify.h"
#include "core/sphere/sphere_map.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace spheremorph::core;

namespace {

struct Clock {
  std::clock_t cpu = std::clock();
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  [[nodiscard]] double cpuSeconds() const { return double(std::clock() - cpu) / CLOCKS_PER_SEC; }
  [[nodiscard]] double wallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
};

// CPU seconds of one call.
template <class F>
double cpuOf(F&& f) {
  const Clock c;
  f();
  return c.cpuSeconds();
}

} // namespace

int main(int argc, char** argv) {
  bool map = true;
  FeatureBarrierSettings barrier;
  std::vector<FeatureMapSolver> solvers{FeatureMapSolver::Barrier};
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-map")) map = false;
    else if (!std::strcmp(argv[i], "--stage-steps") && i + 1 < argc) barrier.newtonPerStage = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--mu-end") && i + 1 < argc) barrier.muEnd = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--stall") && i + 1 < argc) barrier.stallTolerance = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--solver") && i + 1 < argc) {
      const std::string s = argv[++i];
      if (s == "ipopt") solvers = {FeatureMapSolver::Ipopt};
      else if (s == "both") solvers = {FeatureMapSolver::Barrier, FeatureMapSolver::Ipopt};
      else solvers = {FeatureMapSolver::Barrier};
    } else names.push_back(argv[i]);
  }
  if (names.empty()) names = {"cow.off", "bull.off", "cow.off", "triceratops.off", "camel.off", "bear_bis.off"};
  if (names.size() % 2) {
    std::fprintf(stderr, "bench_features: give mesh names in pairs\n");
    return 1;
  }
  const std::string dir = SPHEREMORPH_DATA_DIR;
  std::printf("%-28s %6s %6s | %7s %7s %7s %7s %7s %7s %7s | %7s %-7s %7s | %7s %7s | %5s %5s | %7s %7s %7s %7s | %5s %4s %3s\n",
              "pair", "FA", "FB", "concav", "regions", "graph", "match", "align", "points", "pairing", "map", "solver",
              "total", "wall", "spheres", "pairs", "unmB", "mean0", "max0", "mean1", "max1", "steps", "conv", "ok");
  for (std::size_t i = 0; i < names.size(); i += 2) {
    // A bare name ("cow" or "cow.off") is a CGAL sample; anything with a '/' is a path.
    auto path = [&](const std::string& n) {
      if (n.find('/') != std::string::npos) return n;
      return dir + "/" + n + (n.find('.') == std::string::npos ? ".off" : "");
    };
    Mesh a, b;
    try {
      a = loadMesh(path(names[i])).mesh;
      b = loadMesh(path(names[i + 1])).mesh;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_features: %s\n", e.what());
      return 2;
    }
    const std::string pair = names[i] + " / " + names[i + 1];
    FeatureCorrespondenceOptions o;
    const Clock whole;
    // Steps 1–3 and 6 per model, as computeFeatureAnalysis() runs them.
    double tConc = 0, tReg = 0, tGraph = 0, tPts = 0;
    FeatureAnalysis an[2];
    const Mesh* m[2] = {&a, &b};
    bool failed = false;
    for (int k = 0; k < 2 && !failed; ++k) {
      FeatureAnalysis& x = an[k];
      tConc += cpuOf([&] { x.concavity = computeConcavity(*m[k], o.analysis.concavity, nullProgress()); });
      tReg += cpuOf([&] { x.regions = computeFeatureRegions(*m[k], x.concavity, o.analysis.regions, nullProgress()); });
      tGraph += cpuOf([&] { x.graph = computeRegionGraph(*m[k], x.regions, o.analysis.graph, nullProgress()); });
      tPts += cpuOf([&] { x.points = computeFeaturePoints(*m[k], x.concavity, o.analysis.points, nullProgress()); });
      failed = x.concavity.status != Status::Ok || x.regions.status != Status::Ok || x.graph.status != Status::Ok ||
               x.points.status != Status::Ok;
    }
    if (failed) {
      std::printf("%s: the analysis failed\n", pair.c_str());
      continue;
    }
    // Steps 4–5: matching inside the alignment (its share measured there, in wall time).
    AlignmentResult al;
    const double tAlign = cpuOf([&] {
      al = computeAlignment(a, an[0].graph.reduced, an[0].graph.reducedRegions, b, an[1].graph.reduced,
                            an[1].graph.reducedRegions, o.alignment, nullProgress());
    });
    if (al.status != Status::Ok) {
      std::printf("%s: %s\n", pair.c_str(), al.message.c_str());
      continue;
    }
    FeaturePairs pairs;
    const double tPair = cpuOf([&] {
      pairs = computeFeaturePointPairs(a, an[0].points, an[0].graph.reducedRegions, b, an[1].points,
                                       an[1].graph.reducedRegions, al.matching, al.transform, o.pairing);
    });
    const double before = tConc + tReg + tGraph + tPts + tAlign + tPair;
    const double wallBefore = whole.wallSeconds();
    // The map step starts from the two independent sphere maps (B's in the aligned frame, as the morph does).
    SphereMapResult sa, sb;
    double tSpheres = 0;
    if (map) {
      const Mesh bAligned = transformedMesh(b, al.transform);
      tSpheres = cpuOf([&] {
        sa = computeSphereMap(a, {}, nullProgress());
        sb = computeSphereMap(bAligned, {}, nullProgress());
      });
    }
    for (FeatureMapSolver solver : solvers) {
      double tMap = 0, wallMap = 0, mean0 = 0, max0 = 0, mean1 = 0, max1 = 0;
      int steps = 0;
      bool conv = false, ok = false;
      if (map && sa.status == Status::Ok && sb.status == Status::Ok) {
        FeatureCorrespondenceOptions mo = o;
        mo.map.solver = solver;
        mo.map.barrier = barrier;
        FeatureMapResult r;
        const Clock c;
        r = computeFeatureCorrespondenceMap(b.F, sa.sphere, sb.sphere, pairs, mo, nullProgress());
        tMap = c.cpuSeconds();
        wallMap = c.wallSeconds();
        mean0 = r.meanBeforeDeg;
        max0 = r.maxBeforeDeg;
        mean1 = r.meanAfterDeg;
        max1 = r.maxAfterDeg;
        steps = r.iterations;
        conv = r.converged;
        ok = r.status == Status::Ok && certifySphereMap(r.sphere, b.F).valid() && r.maxEdgeChangeDeg <= o.epsilonDeg;
      }
      std::printf("%-28s %6d %6d | %7.2f %7.2f %7.2f %7.3f %7.2f %7.2f %7.3f | %7.2f %-7s %7.2f | %7.2f %7.2f | %5d %5d | %7.2f %7.2f %7.2f %7.2f | %5d %4s %3s\n",
                  pair.c_str(), a.faceCount(), b.faceCount(), tConc, tReg, tGraph, al.matchingSeconds, tAlign, tPts, tPair,
                  tMap, solver == FeatureMapSolver::Ipopt ? "ipopt" : "barrier", before + tMap, wallBefore + wallMap,
                  tSpheres, static_cast<int>(pairs.pairs.size()), al.matching.unmatchedB, mean0, max0, mean1, max1, steps,
                  conv ? "yes" : "no", ok ? "yes" : "NO");
      std::fflush(stdout);
    }
  }
  std::printf("CPU seconds per step (both models where a step runs per model); match: wall seconds of the region\n"
              "matching inside align (included there); total: CPU of every feature step incl. the map; wall: the same\n"
              "steps in wall-clock time; spheres: CPU of the two independent sphere maps the map step starts from (not\n"
              "in total); mean0/max0 -> mean1/max1: paired angle on the spheres (degrees) before -> after the map step;\n"
              "ok: status Ok, exact certificate valid and every edge within epsilon\n");
  return 0;
}
