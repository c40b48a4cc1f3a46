#pragma once
// Stage 1 of the pipeline (thesis §2.2): a fold-free map of a closed genus-0 mesh onto the unit
// sphere, optimised for morphing.
#include "core/common/json.h"
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/common/status.h"
#include "core/mesh/mesh.h"

#include <string>

namespace spheremorph::core {

// The initial map the optimisation starts from. Laplace and Thermal are the thesis's methods
// (§2.2.1); both detect their failures and then fall back to Progressive. Progressive, the
// default, is the multi-resolution map of progressive_embedding.h: fold-free by construction,
// optimised level by level from a tetrahedron up. On the 14 CGAL meshes it reached a higher
// objective than the Laplacian start wherever that start worked, and the Laplacian start fails
// (after up to 2,000 smoothing iterations) on most meshes over 10k faces.
enum class InitialMapMethod { Laplace, Thermal, Progressive };

// The optimiser of the map (thesis §2.2.2).
enum class SphereSolver {
  Tailored,     // barrier method of eq. 2.4–2.6 with Gauss–Seidel Newton sweeps (fast, default)
  Ipopt,        // eq. 2.4–2.6 solved by Ipopt with exact sparse first and second derivatives
  Brechbuhler,  // eq. 2.1–2.3 (equal areas within a band, orientation for the angle bounds, edge
                // cosines) by Ipopt; slow: cactus needs about 1,300–1,700 iterations
  None,         // keep the initial map
};

// Settings of computeSphereMap().
struct SphereMapOptions {
  InitialMapMethod init = InitialMapMethod::Progressive;
  SphereSolver solver = SphereSolver::Tailored;
  double epsilon = -1;       // orientation margin of eq. 2.5 on det[a b c]; < 0: 0.25·4π/#F
  bool areaMargin = true;    // margin of face f = ε·#F·(area_f / model area) (same mean, bounds the
                             // area ratio below by ε#F/8π); false: the thesis's uniform ε
  int maxIterations = 400;   // Tailored: Gauss–Seidel sweeps; Ipopt, Brechbühler: iterations
  int initIterations = 2000; // Laplacian smoothing iterations before the start counts as failed
  int threads = 2;           // worker threads of the tailored solver
  double brechbuhlerAreaTolerance = 0.2;  // Brechbühler: face areas within (1 ± this)·4π/#F
  std::string cacheDir;      // folder for cached maps; empty: no cache
  LogSink log;
};

// A spherical map and how it was obtained.
struct SphereMapResult {
  Status status = Status::Ok;
  std::string message;       // what went wrong, or a short summary
  MatX3d sphere;             // #V x 3 unit vectors, same vertex order as the mesh

  InitialMapMethod initRequested = InitialMapMethod::Progressive;
  InitialMapMethod initUsed = InitialMapMethod::Progressive;  // Progressive after a fallback
  bool fallbackUsed = false;
  std::string fallbackReason;  // why the requested initial map was rejected
  double initSeconds = 0;
  int initIterations = 0;      // smoothing iterations (Laplace/Thermal) or level sweeps (Progressive)

  SphereSolver solver = SphereSolver::Tailored;
  double optimizeSeconds = 0;
  int iterations = 0;          // sweeps (Tailored) or Ipopt iterations
  bool converged = true;       // Ipopt: whether it reported success
  std::string solverMessage;   // Ipopt: its return status in words ("converged", ...)
  double epsilon = 0;          // the mean margin requested
  bool areaMargin = true;      // whether margins were proportional to face areas
  double marginReached = 1;    // min(1, min_f det_f / margin_f): 1 when every margin holds
  double objective = 0;        // Σ P·map(P) (eq. 2.6), P centred at the solid's centre of mass, |P| <= 1
  double initialObjective = 0; // the same for the initial map

  int flipped = 0;             // exact certificate (must be 0)
  int degenerate = 0;          // exact certificate (must be 0)
  double minDet = 0;           // smallest det[a b c]
  double areaRatioP01 = 0;     // 1st percentile of (sphere area share) / (model area share)
  double areaRatioP99 = 0;     // 99th percentile of the same
  bool fromCache = false;
  double totalSeconds = 0;
};

// Maps a closed genus-0 mesh onto the unit sphere without fold-overs (thesis §2.2): an initial
// map, the optimisation of eq. 2.4–2.6, and an exact certificate. A map that fails the certificate
// is reported as Status::Failed, never returned as a result.
SphereMapResult computeSphereMap(const Mesh& mesh, const SphereMapOptions& options,
                                 Progress& progress = nullProgress());

// The report of a map (keys: vertices, faces, init, init_seconds, init_iterations, solver,
// optimize_seconds, iterations, objective, flipped, degenerate, min_det, area_ratio_p01,
// area_ratio_p99, and more).
Json sphereMapReportJson(const SphereMapResult& result, const Mesh& mesh);

// Names used on the command line and in reports ("laplace", "thermal", "progressive";
// "tailored", "ipopt", "brechbuhler", "none").
const char* initialMapName(InitialMapMethod method);
const char* sphereSolverName(SphereSolver solver);
// Parses those names; returns false for an unknown one.
bool parseInitialMapMethod(const std::string& name, InitialMapMethod& out);
bool parseSphereSolver(const std::string& name, SphereSolver& out);

} // namespace spheremorph::core
