#include "core/io/project_file.h"

#include "core/common/json.h"
#include "core/common/status.h"

#include <cmath>
#include <filesystem>

namespace spheremorph::core {

namespace {

constexpr const char* kFormat = "spheremorph-project";
constexpr int kVersion = 1;

// Reads typed members of one JSON object, turning every mismatch into a named BadInput error.
class Reader {
public:
  Reader(const Json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object_.is_object()) fail("is not an object");
  }
  [[noreturn]] void fail(const std::string& what) const { throw Error(Status::BadInput, where_ + " " + what); }
  [[nodiscard]] const Json* member(const std::string& key) const {
    const auto found = object_.find(key);
    return found == object_.end() ? nullptr : &*found;
  }
  [[nodiscard]] std::string string(const std::string& key, const std::string& fallback) const {
    const Json* j = member(key);
    if (!j) return fallback;
    if (!j->is_string()) fail("'" + key + "' must be a string");
    return j->get<std::string>();
  }
  [[nodiscard]] double number(const std::string& key, double fallback) const {
    const Json* j = member(key);
    if (!j) return fallback;
    if (!j->is_number() || !std::isfinite(j->get<double>())) fail("'" + key + "' must be a finite number");
    return j->get<double>();
  }
  [[nodiscard]] int integer(const std::string& key, int fallback, int lo, int hi) const {
    const double d = number(key, fallback);
    if (d != std::floor(d) || d < lo || d > hi)
      fail("'" + key + "' must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(d);
  }
  [[nodiscard]] bool boolean(const std::string& key, bool fallback) const {
    const Json* j = member(key);
    if (!j) return fallback;
    if (!j->is_boolean()) fail("'" + key + "' must be true or false");
    return j->get<bool>();
  }
  template <std::size_t N>
  void numbers(const std::string& key, std::array<double, N>& out) const {
    const Json* j = member(key);
    if (!j) return;
    if (!j->is_array() || j->size() != N) fail("'" + key + "' must be an array of " + std::to_string(N) + " numbers");
    for (std::size_t i = 0; i < N; ++i) {
      const Json& x = (*j)[i];
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail("'" + key + "' must hold finite numbers");
      out[i] = x.get<double>();
    }
  }

private:
  const Json& object_;
  std::string where_;
};

Json encodePair(const FeaturePair& p) {
  Json j = {{"a", p.a}, {"b", p.b}, {"origin", pairOriginName(p.origin)}, {"enabled", p.enabled}};
  if (!p.name.empty()) j["name"] = p.name;
  return j;
}

FeaturePair decodePair(const Json& j, const std::string& where) {
  const Reader r(j, where);
  if (!r.member("a") || !r.member("b")) r.fail("needs the vertex indices 'a' and 'b'");
  FeaturePair p;
  p.a = r.integer("a", 0, 0, 1 << 30);
  p.b = r.integer("b", 0, 0, 1 << 30);
  const std::string origin = r.string("origin", "manual");
  if (origin == "auto") p.origin = PairOrigin::Auto;
  else if (origin == "manual") p.origin = PairOrigin::Manual;
  else r.fail("'origin' must be \"auto\" or \"manual\"");
  p.enabled = r.boolean("enabled", true);
  p.name = r.string("name", "");
  return p;
}

} // namespace

std::string encodeProject(const ProjectFile& p) {
  const Json options = {{"initial_map", initialMapName(p.options.initialMap)},
                        {"orientation_epsilon", p.options.orientationEpsilon},
                        {"feature_epsilon_deg", p.options.featureEpsilonDeg},
                        {"features", p.options.features},
                        {"auto_pairs", p.options.autoPairs},
                        {"auto_pair_method", autoPairMethodName(p.options.pairMethod)},
                        {"path", pathMethodName(p.options.path)},
                        {"map", interSurfaceMethodName(p.options.map)},
                        {"max_error", p.options.maxError},
                        {"overlay", overlayName(p.options.relaxOverlay)},
                        {"same_mesh", sameMeshName(p.options.sameMeshByIndex)},
                        {"frame_count", p.options.frameCount}};
  Json pairs = Json::array();
  for (const auto& pair : p.pairs.pairs) pairs.push_back(encodePair(pair));
  Json view = {{"name", p.view}, {"t", p.t}};
  if (p.hasCamera) {
    const auto& c = p.camera;
    view["camera"] = {{"target", c.target}, {"distance", c.distance}, {"rotation", c.rotation}};
  }
  const Json root = {{"format", kFormat}, {"version", kVersion}, {"model_a", p.modelA}, {"model_b", p.modelB},
                     {"options", options}, {"pairs_edited", p.pairsEdited}, {"pairs", pairs}, {"view", view}};
  return jsonText(root);
}

ProjectFile decodeProject(const std::string& text, const std::string& fileName) {
  Json root;
  try {
    root = parseJson(text);
  } catch (const Error& e) {
    throw Error(Status::BadInput, fileName + ": not a project file (" + e.what() + ")");
  }
  const Reader r(root, fileName + ":");
  if (r.string("format", "") != kFormat) r.fail("is not a Spheremorph project (no \"format\": \"spheremorph-project\")");
  const int version = r.integer("version", 0, 0, 1 << 30);
  if (version > kVersion) r.fail("was written by a newer Spheremorph (project version " + std::to_string(version) + ")");
  ProjectFile p;
  p.modelA = r.string("model_a", "");
  p.modelB = r.string("model_b", "");
  if (p.modelA.empty() || p.modelB.empty()) r.fail("must name both models ('model_a' and 'model_b')");
  if (const Json* o = r.member("options")) {
    const Reader opt(*o, fileName + ": options:");
    const std::string init = opt.string("initial_map", initialMapName(p.options.initialMap));
    if (!parseInitialMapMethod(init, p.options.initialMap)) opt.fail("unknown 'initial_map' \"" + init + "\"");
    p.options.orientationEpsilon = opt.number("orientation_epsilon", p.options.orientationEpsilon);
    p.options.featureEpsilonDeg = opt.number("feature_epsilon_deg", p.options.featureEpsilonDeg);
    if (p.options.featureEpsilonDeg <= 0 || p.options.featureEpsilonDeg > 90) opt.fail("'feature_epsilon_deg' must lie in (0, 90]");
    p.options.features = opt.boolean("features", p.options.features);
    p.options.autoPairs = opt.boolean("auto_pairs", p.options.autoPairs);
    const std::string pairMethod = opt.string("auto_pair_method", autoPairMethodName(p.options.pairMethod));
    if (!parseAutoPairMethod(pairMethod, p.options.pairMethod))
      opt.fail("unknown 'auto_pair_method' \"" + pairMethod + "\" (extremities or feature-points)");
    const std::string path = opt.string("path", pathMethodName(p.options.path));
    if (!parsePathMethod(path, p.options.path)) opt.fail("unknown 'path' \"" + path + "\" (rigid or linear)");
    const std::string map = opt.string("map", interSurfaceMethodName(p.options.map));
    if (!parseInterSurfaceMethod(map, p.options.map)) opt.fail("unknown 'map' \"" + map + "\" (low-distortion or thesis)");
    p.options.maxError = opt.number("max_error", p.options.maxError);
    if (!(p.options.maxError >= 0 && p.options.maxError < 0.1)) opt.fail("'max_error' must lie in [0, 0.1)");
    const std::string overlay = opt.string("overlay", overlayName(p.options.relaxOverlay));
    if (!parseOverlay(overlay, p.options.relaxOverlay)) opt.fail("unknown 'overlay' \"" + overlay + "\" (relaxed or exact)");
    const std::string sameMesh = opt.string("same_mesh", sameMeshName(p.options.sameMeshByIndex));
    if (!parseSameMesh(sameMesh, p.options.sameMeshByIndex)) opt.fail("unknown 'same_mesh' \"" + sameMesh + "\" (index or map)");
    p.options.frameCount = opt.integer("frame_count", p.options.frameCount, 2, 100000);
  }
  p.pairsEdited = r.boolean("pairs_edited", false);
  if (const Json* pairs = r.member("pairs")) {
    if (!pairs->is_array()) r.fail("'pairs' must be an array");
    int index = 0;
    for (const Json& j : *pairs)
      p.pairs.pairs.push_back(decodePair(j, fileName + ": pair " + std::to_string(++index) + ":"));
  }
  if (const Json* v = r.member("view")) {
    const Reader view(*v, fileName + ": view:");
    p.view = view.string("name", "");
    p.t = view.number("t", 0);
    if (p.t < 0 || p.t > 1) view.fail("'t' must lie in [0, 1]");
    if (const Json* c = view.member("camera")) {
      const Reader cam(*c, fileName + ": camera:");
      p.hasCamera = true;
      cam.numbers("target", p.camera.target);
      cam.numbers("rotation", p.camera.rotation);
      p.camera.distance = cam.number("distance", p.camera.distance);
      if (p.camera.distance <= 0) cam.fail("'distance' must be positive");
    }
  }
  return p;
}

std::string pathRelativeTo(const std::string& path, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(path), ec);
  const fs::path base = fs::weakly_canonical(fs::absolute(folder), ec);
  if (ec) return path;
  const fs::path rel = abs.lexically_relative(base);
  if (rel.empty() || *rel.begin() == "..") return abs.string();
  return rel.string();
}

std::string pathResolvedFrom(const std::string& path, const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute() || folder.empty()) return p.lexically_normal().string();
  return (fs::path(folder) / p).lexically_normal().string();
}

} // namespace spheremorph::core
