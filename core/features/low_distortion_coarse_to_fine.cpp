#include "core/features/low_distortion_coarse_to_fine.h"

#include "core/sphere/sphere_hierarchy.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace spheremorph::core {

namespace {

// The enabled pairs' vertices on one side (a: A's, else B's).
std::vector<int> pairedVertices(const FeaturePairs& pairs, bool a) {
  std::vector<int> out;
  for (const FeaturePair& p : pairs.pairs)
    if (p.enabled) out.push_back(a ? p.a : p.b);
  return out;
}

// The pairs renumbered to the coarse vertices (every enabled pair's vertices are kept).
FeaturePairs coarsePairs(const FeaturePairs& pairs, const SphereHierarchy& ha, int nva, const SphereHierarchy& hb,
                         int nvb) {
  std::vector<int> ia(nva, -1), ib(nvb, -1);
  for (std::size_t i = 0; i < ha.coarseVertices.size(); ++i) ia[ha.coarseVertices[i]] = static_cast<int>(i);
  for (std::size_t i = 0; i < hb.coarseVertices.size(); ++i) ib[hb.coarseVertices[i]] = static_cast<int>(i);
  FeaturePairs out = pairs;
  for (FeaturePair& p : out.pairs)
    if (p.enabled) {
      p.a = ia[p.a];
      p.b = ib[p.b];
    }
  return out;
}

// The pairs with A's and B's vertices exchanged.
FeaturePairs swappedPairs(const FeaturePairs& pairs) {
  FeaturePairs out = pairs;
  for (FeaturePair& p : out.pairs) std::swap(p.a, p.b);
  return out;
}

} // namespace

int coarseMeshLevel(const LowDistortionMapOptions& options, Eigen::Index nva, Eigen::Index nvb) {
  if (std::min(nva, nvb) < options.coarseToFineFrom) return 0;
  for (int level : options.coarseMeshVertices)
    if (level > 0 && std::min(nva, nvb) > 2 * static_cast<Eigen::Index>(level)) return level;
  return 0;
}

LowDistortionMapResult coarseToFineLowDistortionMap(const MatX3d& VA, const MatX3i& FA, const MatX3d& sphereA,
                                                    const MatX3d& VB, const MatX3i& FB, const MatX3d& startB,
                                                    const FeaturePairs& pairs, const LowDistortionMapOptions& options,
                                                    Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  LowDistortionMapResult r;
  SubProgress simplifying(progress, 0, 0.05), throughSmaller(progress, 0.05, 0.2), alone(progress, 0.2, 0.3),
      fine(progress, 0.3, 0.97), settling(progress, 0.97, 1);
  const int level = coarseMeshLevel(options, VA.rows(), VB.rows());
  const SphereHierarchy ha = simplifyOnSphere(VA, FA, sphereA, pairedVertices(pairs, true), level, simplifying);
  const SphereHierarchy hb = simplifyOnSphere(VB, FB, startB, pairedVertices(pairs, false), level, simplifying);
  // The coarse models are solved through the smaller levels; the full ones take a single level.
  LowDistortionMapOptions smallerLevels = options, coarseOptions = options;
  std::erase_if(smallerLevels.coarseMeshVertices, [&](int l) { return l >= level; });
  smallerLevels.coarseToFineFrom = 0;
  coarseOptions.coarseMeshVertices.clear();
  // The full level pulls every pair again, so the simplified models may let the automatic ones go.
  LowDistortionMapOptions simplified = coarseOptions;
  smallerLevels.releaseInLastPass = simplified.releaseInLastPass = true;
  auto singleLevel = [&] { return computeLowDistortionMap(VA, FA, sphereA, VB, FB, startB, pairs, coarseOptions, fine); };
  auto cancelledResult = [&] {
    r.status = Status::Cancelled;
    r.message = "cancelled";
    return r;
  };
  // A model the collapses could not take down to half its size gains nothing from the coarse level.
  if (2 * ha.coarseVertices.size() > static_cast<std::size_t>(VA.rows()) ||
      2 * hb.coarseVertices.size() > static_cast<std::size_t>(VB.rows()))
    return singleLevel();
  const FeaturePairs cp = coarsePairs(pairs, ha, static_cast<int>(VA.rows()), hb, static_cast<int>(VB.rows()));
  if (progress.cancelled()) return cancelledResult();
  const MatX3d cVA = coarseRows(ha, VA), cSA = coarseRows(ha, sphereA), cVB = coarseRows(hb, VB), cSB = coarseRows(hb, startB);
  r = computeLowDistortionMap(cVA, ha.coarseF, cSA, cVB, hb.coarseF, cSB, cp, smallerLevels, throughSmaller);
  if (progress.cancelled()) return cancelledResult();
  if (r.status != Status::Ok) return r;
  // Through the smaller levels the coarse models can settle where the level alone would not, for
  // better (dino -> bull) or worse (bunny00 -> bear): both are solved, the lower energy both ways wins.
  if (r.coarseMesh.levels > 0) {
    LowDistortionMapResult direct = computeLowDistortionMap(cVA, ha.coarseF, cSA, cVB, hb.coarseF, cSB, cp, simplified, alone);
    if (progress.cancelled()) return cancelledResult();
    const int both = r.iterations + direct.iterations;
    if (direct.status == Status::Ok && interSurfaceEnergy(cVA, ha.coarseF, direct.sphereA, cVB, hb.coarseF, direct.sphere) <
                                           interSurfaceEnergy(cVA, ha.coarseF, r.sphereA, cVB, hb.coarseF, r.sphere))
      r = std::move(direct);
    r.iterations = both;
  }
  const ProlongedSphereMap pa = prolongSphereMap(ha, r.sphereA, fine);
  const ProlongedSphereMap pb = prolongSphereMap(hb, r.sphere, fine);
  if (progress.cancelled()) return cancelledResult();
  if (!pa.ok || !pb.ok) return singleLevel();
  // The full level: both maps relaxed by their own energies (the carried-back maps are crumpled
  // where a coarse triangle folded a fine one), then one pass that moves A's map against B's, kept
  // only where the whole lowers the energy both ways against the maps as carried back; otherwise
  // the own energies' phases run alone. A's pass is the single level's last pass, and the
  // distortion is weighed by A's area. A pass of B's map first, as the single level runs them,
  // raised the energy both ways (camel -> bear_bis 131 -> 187; mean distortion 3.54 carried back,
  // 6.27 after both passes, 2.95 after A's alone, 2.63 with the own energies first).
  LowDistortionMapOptions fineOptions = coarseOptions;
  fineOptions.passes = 1;
  fineOptions.relaxIterations = options.fineRelaxIterations;
  const FeaturePairs swapped = swappedPairs(pairs);
  auto fineLevel = [&](Progress& p) {
    LowDistortionMapResult f = computeLowDistortionMap(VB, FB, pb.sphere, VA, FA, pa.sphere, swapped, fineOptions, p);
    std::swap(f.sphere, f.sphereA);
    return f;
  };
  LowDistortionMapResult out;
  bool relaxed = false;
  if (options.fineRelaxIterations > 0) {
    out = fineLevel(fine);
    if (out.status == Status::Cancelled) return out;
    relaxed = out.status == Status::Ok && interSurfaceEnergy(VA, FA, out.sphereA, VB, FB, out.sphere) <
                                              interSurfaceEnergy(VA, FA, pa.sphere, VB, FB, pb.sphere);
  }
  if (!relaxed) {
    fineOptions.relaxIterations = 0;  // the own energies' phases only, the pairs set and both maps certified
    const int tried = out.iterations;
    out = fineLevel(settling);
    out.iterations += tried;
  }
  out.coarseMesh = {static_cast<int>(ha.coarseVertices.size()), static_cast<int>(hb.coarseVertices.size()),
                    r.iterations, pa.fallbacks + pb.fallbacks, relaxed, 1 + r.coarseMesh.levels};
  out.iterations += r.iterations;
  out.coarsePulls += r.coarsePulls;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

} // namespace spheremorph::core
