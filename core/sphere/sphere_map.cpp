#include "core/sphere/sphere_map.h"

#include "core/mesh/connectivity.h"
#include "core/mesh/vertex_order.h"
#include "core/sphere/certify.h"
#include "core/sphere/initial_maps.h"
#include "core/sphere/ipopt_sphere.h"
#include "core/sphere/progressive_embedding.h"
#include "core/sphere/sphere_cache.h"
#include "core/sphere/sphere_geometry.h"
#include "core/sphere/vertex_barrier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace spheremorph::core {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One-line reason why `mesh` cannot be mapped, or "". (The connectivity finds a boundary edge
// and one used twice in the same direction, an inconsistent orientation; a separate check of the
// directed edges took 0.7 s more at 1.2M faces.) Polls `progress` after the connectivity and
// returns "" on a cancel, which the caller's next poll reports.
std::string meshProblem(const Mesh& mesh, const Progress& progress) {
  const std::string name = mesh.name.empty() ? "the mesh" : mesh.name;
  const int nV = mesh.vertexCount(), nF = mesh.faceCount();
  if (nV < 4 || nF < 4) return name + ": too small to map onto a sphere (needs at least a tetrahedron)";
  if (!mesh.V.allFinite()) return name + ": has non-finite vertex coordinates";
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= nV) return name + ": a face refers to a vertex that does not exist";
  Connectivity c;
  try {
    c = buildConnectivity(mesh.F, nV);
  } catch (const Error& e) {
    return name + ": " + e.what() + "; repair it first";
  }
  if (progress.cancelled()) return "";
  for (int t : c.twin)
    if (t < 0) return name + ": the surface has a boundary (it is not closed); repair it first";
  for (int o : c.outgoing)
    if (o < 0) return name + ": has vertices that no face uses; repair it first";
  const int euler = nV - c.edgeCount() + nF;
  if (euler != 2) {
    std::ostringstream os;
    os << name << ": Euler characteristic " << euler << " (genus " << (2 - euler) / 2
       << "); only closed genus-0 surfaces can be mapped to a sphere";
    return os.str();
  }
  for (int f = 0; f < nF; ++f)
    if (mesh.F(f, 0) == mesh.F(f, 1) || mesh.F(f, 1) == mesh.F(f, 2) || mesh.F(f, 0) == mesh.F(f, 2))
      return name + ": has a face that uses a vertex twice";
  return "";
}

std::string cacheSalt(const SphereMapOptions& o) {
  std::ostringstream os;
  os.precision(17);
  os << "spheremap-v7|" << initialMapName(o.init) << '|' << sphereSolverName(o.solver) << '|' << o.epsilon << '|'
     << o.maxIterations << '|' << o.initIterations << '|' << o.areaMargin;
  if (o.solver == SphereSolver::Brechbuhler) os << '|' << o.brechbuhlerAreaTolerance;
  return os.str();
}

void fillCertificate(SphereMapResult& r, const Mesh& mesh, const MatX3d& P) {
  const SphereCertificate cert = certifySphereMap(r.sphere, mesh.F);
  r.flipped = cert.flipped;
  r.degenerate = cert.degenerate;
  r.minDet = cert.minDet;
  r.objective = sphereObjective(r.sphere, P);
  areaRatioPercentiles(r.sphere, mesh.V, mesh.F, r.areaRatioP01, r.areaRatioP99);
  if (!cert.valid()) {
    std::ostringstream os;
    os << "the spherical map failed certification: " << cert.flipped << " flipped, " << cert.degenerate
       << " degenerate triangles, covering degree " << cert.degree;
    r.status = Status::Failed;
    r.message = os.str();
    r.sphere.resize(0, 3);
  }
}

// Steps 1–3 of computeSphereMap() on a validated mesh; false when it stopped early (cancelled or
// failed, with r's status and message set).
bool mapValidated(const Mesh& mesh, const SphereMapOptions& options, const std::string& name, SphereMapResult& r,
                  Progress& progress) {
  const int nF = mesh.faceCount();
  const MatX3d P = normalisedTargets(mesh.V, mesh.F);
  const Eigen::VectorXd faceEps = faceMargins(mesh.V, mesh.F, r.epsilon, options.areaMargin);
  if (progress.cancelled()) {
    r.status = Status::Cancelled;
    r.message = "cancelled";
    return false;
  }
  // 1. Initial map (thesis §2.2.1), with detection of its failures and a constructed fallback.
  SubProgress initProgress(progress, 0.0, 0.3);
  MatX3d X;
  auto tInit = std::chrono::steady_clock::now();
  if (options.init == InitialMapMethod::Laplace || options.init == InitialMapMethod::Thermal) {
    InitialMap m = options.init == InitialMapMethod::Laplace
                       ? laplaceInitialMap(mesh.F, P, options.initIterations, initProgress)
                       : thermalInitialMap(mesh.F, mesh.V, options.initIterations, initProgress);
    r.initIterations = m.iterations;
    if (m.cancelled) {
      r.status = Status::Cancelled;
      r.message = "cancelled";
      return false;
    }
    if (m.ok && certifySphereMap(m.X, mesh.F).valid()) {
      X = std::move(m.X);
    } else {
      r.fallbackUsed = true;
      r.fallbackReason = m.ok ? "the initial map failed the exact certificate" : m.message;
      logTo(options.log, LogLevel::Warning,
            name + ": " + initialMapName(options.init) + " initial map rejected (" + r.fallbackReason +
                "); using the progressive embedding, fold-free by construction");
    }
  }
  if (X.rows() == 0) {
    ProgressiveEmbedding pe = progressiveEmbedding(mesh.F, mesh.vertexCount(), P, r.epsilon, initProgress);
    if (pe.cancelled) {
      r.status = Status::Cancelled;
      r.message = "cancelled";
      return false;
    }
    if (!pe.ok) {
      r.status = Status::Failed;
      r.message = name + ": " + pe.message;
      return false;
    }
    r.initUsed = InitialMapMethod::Progressive;
    r.initIterations = pe.levels;
    X = std::move(pe.X);
  }
  // The thesis maps have an arbitrary orientation (thermal: poles on the diameter, longitude from
  // the cut); a rotation keeps them fold-free and puts them where the objective wants them.
  alignToTargets(X, P);
  if (!certifySphereMap(X, mesh.F).valid()) {
    r.status = Status::Failed;
    r.message = name + ": the aligned initial map failed certification";
    return false;
  }
  r.initSeconds = secondsSince(tInit);
  r.initialObjective = sphereObjective(X, P);

  // 2. Optimisation (thesis §2.2.2).
  SubProgress optProgress(progress, 0.3, 1.0);
  const auto tOpt = std::chrono::steady_clock::now();
  switch (options.solver) {
  case SphereSolver::Tailored: {
    BarrierSettings s;
    s.maxSweeps = options.maxIterations;
    s.threads = options.threads;
    const BarrierStats st = optimizeBarrier(X, mesh.F, P, faceEps, s, optProgress);
    r.iterations = st.sweeps;
    if (st.cancelled) {
      r.status = Status::Cancelled;
      r.message = "cancelled";
      return false;
    }
    break;
  }
  case SphereSolver::Ipopt:
  case SphereSolver::Brechbuhler: {
    BrechbuhlerSettings bs;
    bs.epsilon = r.epsilon;  // uniform: the faces are to have equal areas
    bs.areaTolerance = options.brechbuhlerAreaTolerance;
    bs.maxIterations = options.maxIterations;
    const IpoptSphereResult ir = options.solver == SphereSolver::Ipopt
                                     ? ipoptThesisMap(X, mesh.F, P, faceEps, options.maxIterations, optProgress)
                                     : ipoptBrechbuhlerMap(X, mesh.F, bs, optProgress);
    r.iterations = ir.iterations;
    r.converged = ir.converged;
    if (ir.cancelled) {
      r.status = Status::Cancelled;
      r.message = "cancelled";
      return false;
    }
    r.solverMessage = ir.message;
    if (!ir.converged) logTo(options.log, LogLevel::Warning, name + ": Ipopt: " + ir.message);
    X = ir.X;
    break;
  }
  case SphereSolver::None: break;
  }
  r.optimizeSeconds = secondsSince(tOpt);
  normaliseRows(X);
  r.sphere = std::move(X);

  // 3. Exact certificate.
  fillCertificate(r, mesh, P);
  if (r.status == Status::Ok) {
    double ratio = 1.0;
    for (int f = 0; f < nF; ++f)
      ratio = std::min(ratio, tripleProduct(rowOf(r.sphere, mesh.F(f, 0)), rowOf(r.sphere, mesh.F(f, 1)),
                                            rowOf(r.sphere, mesh.F(f, 2))) / faceEps[f]);
    r.marginReached = ratio;
  }
  return true;
}

} // namespace

SphereMapResult computeSphereMap(const Mesh& mesh, const SphereMapOptions& options, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SphereMapResult r;
  r.initRequested = r.initUsed = options.init;
  r.solver = options.solver;
  const int nF = mesh.faceCount();
  r.epsilon = options.epsilon >= 0 ? options.epsilon : automaticEpsilon(nF);
  // Each step before the solver's own polls is polled after (1.2M faces: 2.1 s without).
  auto cancelledHere = [&] {
    if (!progress.cancelled()) return false;
    r.status = Status::Cancelled;
    r.message = "cancelled";
    r.totalSeconds = secondsSince(t0);
    return true;
  };
  if (const std::string problem = meshProblem(mesh, progress); !problem.empty()) {
    r.status = Status::BadInput;
    r.message = problem;
    return r;
  }
  if (cancelledHere()) return r;
  r.areaMargin = options.areaMargin;
  const std::string name = mesh.name.empty() ? "mesh" : mesh.name;

  std::string cachePath;
  if (!options.cacheDir.empty()) {
    cachePath = sphereCachePath(options.cacheDir, sphereCacheKey(mesh.V, mesh.F, cacheSalt(options)));
    MatX3d cached;
    if (loadCachedSphere(cachePath, mesh.vertexCount(), nF, cached) && certifySphereMap(cached, mesh.F).valid()) {
      r.sphere = std::move(cached);
      r.fromCache = true;
      fillCertificate(r, mesh, normalisedTargets(mesh.V, mesh.F));
      r.initialObjective = r.objective;
      r.message = name + ": spherical map read from the cache";
      logTo(options.log, LogLevel::Info, r.message + " (" + cachePath + ")");
      r.totalSeconds = secondsSince(t0);
      return r;
    }
  }

  // The solver sweeps over vertices and reads their neighbours: in the order of a Hilbert curve
  // those are mostly in cache (bunny00 subdivided to 300k faces: 11.0–11.4 s in all against
  // 13.0–14.2 s in the file's order, run back to back).
  const std::vector<int> order = spatialVertexOrder(mesh.V);
  if (cancelledHere()) return r;
  const Mesh ordered = reorderedMesh(mesh, order);
  if (cancelledHere()) return r;
  if (!mapValidated(ordered, options, name, r, progress)) {
    r.totalSeconds = secondsSince(t0);
    return r;
  }
  if (r.sphere.rows() > 0) {
    MatX3d sphere(r.sphere.rows(), 3);
    for (std::size_t i = 0; i < order.size(); ++i) sphere.row(order[i]) = r.sphere.row(static_cast<Eigen::Index>(i));
    r.sphere = std::move(sphere);
  }
  r.totalSeconds = secondsSince(t0);
  if (r.status != Status::Ok) {
    if (!r.converged)
      r.message += " (Ipopt stopped before converging and its iterates may leave the feasible set; allow more "
                   "iterations or use the tailored solver)";
    r.message = name + ": " + r.message;
    return r;
  }
  std::ostringstream os;
  os << name << ": fold-free spherical map (" << initialMapName(r.initUsed) << " start, "
     << sphereSolverName(r.solver) << ", objective " << r.objective;
  if (!r.solverMessage.empty()) os << "; Ipopt " << r.solverMessage;
  os << ")";
  r.message = os.str();
  if (!cachePath.empty() && !storeCachedSphere(cachePath, r.sphere, nF))
    logTo(options.log, LogLevel::Warning, name + ": could not write the cache file " + cachePath);
  progress.report(1.0, "spherical map done");
  return r;
}

Json sphereMapReportJson(const SphereMapResult& r, const Mesh& mesh) {
  Json j = Json::object();
  j["status"] = statusName(r.status);
  j["message"] = r.message;
  j["vertices"] = mesh.vertexCount();
  j["faces"] = mesh.faceCount();
  j["init"] = initialMapName(r.initUsed);
  j["init_requested"] = initialMapName(r.initRequested);
  j["init_fallback"] = r.fallbackUsed;
  if (r.fallbackUsed) j["init_fallback_reason"] = r.fallbackReason;
  j["init_seconds"] = r.initSeconds;
  j["init_iterations"] = r.initIterations;
  j["initial_objective"] = r.initialObjective;
  j["solver"] = sphereSolverName(r.solver);
  j["optimize_seconds"] = r.optimizeSeconds;
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  if (!r.solverMessage.empty()) j["solver_message"] = r.solverMessage;
  j["epsilon"] = r.epsilon;
  j["margin"] = r.areaMargin ? "area" : "uniform";
  j["margin_reached"] = r.marginReached;
  j["objective"] = r.objective;
  j["flipped"] = r.flipped;
  j["degenerate"] = r.degenerate;
  j["min_det"] = r.minDet;
  j["area_ratio_p01"] = r.areaRatioP01;
  j["area_ratio_p99"] = r.areaRatioP99;
  j["from_cache"] = r.fromCache;
  j["total_seconds"] = r.totalSeconds;
  return j;
}

const char* initialMapName(InitialMapMethod m) {
  switch (m) {
  case InitialMapMethod::Laplace: return "laplace";
  case InitialMapMethod::Thermal: return "thermal";
  case InitialMapMethod::Progressive: return "progressive";
  }
  return "?";
}

const char* sphereSolverName(SphereSolver s) {
  switch (s) {
  case SphereSolver::Tailored: return "tailored";
  case SphereSolver::Ipopt: return "ipopt";
  case SphereSolver::Brechbuhler: return "brechbuhler";
  case SphereSolver::None: return "none";
  }
  return "?";
}

bool parseInitialMapMethod(const std::string& n, InitialMapMethod& out) {
  for (auto m : {InitialMapMethod::Laplace, InitialMapMethod::Thermal, InitialMapMethod::Progressive})
    if (n == initialMapName(m)) {
      out = m;
      return true;
    }
  return false;
}

bool parseSphereSolver(const std::string& n, SphereSolver& out) {
  for (auto s : {SphereSolver::Tailored, SphereSolver::Ipopt, SphereSolver::Brechbuhler, SphereSolver::None})
    if (n == sphereSolverName(s)) {
      out = s;
      return true;
    }
  return false;
}

} // namespace spheremorph::core
