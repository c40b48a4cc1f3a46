#include "core/io/gltf_writer.h"

#include "core/common/json.h"
#include "core/common/status.h"
#include "core/io/check_cancel.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

namespace spheremorph::core {

namespace {

// The message of a cancel, polled every few thousand rows (or 48 KiB of base64 input).
constexpr const char* kCancelled = "the glTF export was cancelled";

std::string base64(const std::string& in, Progress& progress) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    checkCancel(progress, i / 3, kCancelled);
    const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += table[(n >> 6) & 63];
    out += table[n & 63];
  }
  if (i < in.size()) {
    unsigned n = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) n |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

class Builder {
public:
  explicit Builder(Progress& progress) : progress_(progress) {}
  // Appends float data (rows x cols) as an accessor; returns its index.
  template <typename Matrix>
  // target: the buffer view's binding (34962 vertex attributes; 0 for animation data, which has none).
  int addFloats(const Matrix& m, int cols, const char* type, bool minMax, int target = 34962) {
    align();
    const std::size_t offset = buffer_.size();
    Eigen::VectorXd lo = Eigen::VectorXd::Constant(cols, 1e300), hi = Eigen::VectorXd::Constant(cols, -1e300);
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      checkCancel(progress_, static_cast<std::size_t>(r), kCancelled);
      for (int c = 0; c < cols; ++c) {
        const float f = static_cast<float>(m(r, c));
        lo(c) = std::min(lo(c), double(f));
        hi(c) = std::max(hi(c), double(f));
        append(&f, sizeof f);
      }
    }
    Json acc = {{"bufferView", addView(offset, buffer_.size() - offset, target)},
                {"componentType", 5126},
                {"count", m.rows()},
                {"type", type}};
    if (minMax && m.rows() > 0) {
      acc["min"] = std::vector<double>(lo.begin(), lo.end());
      acc["max"] = std::vector<double>(hi.begin(), hi.end());
    }
    return addAccessor(std::move(acc));
  }
  int addIndices(const MatX3i& F) {
    align();
    const std::size_t offset = buffer_.size();
    for (Eigen::Index r = 0; r < F.rows(); ++r) {
      checkCancel(progress_, static_cast<std::size_t>(r), kCancelled);
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t i = static_cast<std::uint32_t>(F(r, c));
        append(&i, sizeof i);
      }
    }
    return addAccessor({{"bufferView", addView(offset, buffer_.size() - offset, 34963)},
                        {"componentType", 5125},
                        {"count", F.rows() * 3},
                        {"type", "SCALAR"}});
  }
  // Appends raw bytes (an image file) as a buffer view without a target; returns the view's index.
  int addBytes(const std::string& bytes) {
    align();
    const std::size_t offset = buffer_.size();
    buffer_ += bytes;
    return addView(offset, bytes.size(), 0);
  }
  std::string& buffer() { return buffer_; }
  Json& views() { return views_; }
  Json& accessors() { return accessors_; }

private:
  void align() {
    while (buffer_.size() % 4) buffer_ += '\0';
  }
  void append(const void* p, std::size_t n) { buffer_.append(static_cast<const char*>(p), n); }
  // Appends an accessor; returns its index.
  int addAccessor(Json accessor) {
    accessors_.push_back(std::move(accessor));
    return static_cast<int>(accessors_.size()) - 1;
  }
  int addView(std::size_t offset, std::size_t length, int target) {
    Json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (target != 0) v["target"] = target;
    views_.push_back(std::move(v));
    return static_cast<int>(views_.size()) - 1;
  }
  Progress& progress_;
  std::string buffer_;
  Json views_ = Json::array();
  Json accessors_ = Json::array();
};

// The glTF animation that plays the base mesh and then each of `targets` morph targets in turn
// over `seconds`: key k at k·seconds/targets, where target k (1-based) has weight 1.
Json sequenceAnimation(Builder& b, int targets, double seconds) {
  Eigen::VectorXd times(targets + 1);
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero((targets + 1) * targets, 1);
  for (int k = 0; k <= targets; ++k) {
    times(k) = seconds * k / targets;
    if (k > 0) weights(k * targets + (k - 1), 0) = 1.0;
  }
  const int input = b.addFloats(times, 1, "SCALAR", true, 0);
  const int output = b.addFloats(weights, 1, "SCALAR", false, 0);
  const Json sampler = {{"input", input}, {"output", output}, {"interpolation", "LINEAR"}};
  const Json channel = {{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}};
  return {{"name", "morph"}, {"samplers", Json::array({sampler})}, {"channels", Json::array({channel})}};
}

// An image file's bytes and glTF MIME type, or nullopt when it is missing or neither PNG nor JPEG
// (the only formats glTF 2.0 allows without extensions).
std::optional<std::pair<std::string, std::string>> readImage(const std::string& path) {
  if (path.empty()) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0) return std::pair{std::move(bytes), std::string("image/png")};
  if (bytes.rfind("\xFF\xD8\xFF", 0) == 0) return std::pair{std::move(bytes), std::string("image/jpeg")};
  return std::nullopt;
}

// The document's materials, images, textures and sampler: one material per entry of `materials`
// (a grey default when there is none); base-colour and normal textures embedded in the buffer.
struct MaterialTables {
  Json materials = Json::array(), images = Json::array(), textures = Json::array();
};

MaterialTables materialTables(Builder& b, const std::vector<Material>& materials) {
  MaterialTables t;
  std::map<std::string, int> textureOf;  // image file -> texture index (a file used twice is embedded once)
  const auto texture = [&](const std::string& path) -> std::optional<int> {
    if (const auto found = textureOf.find(path); found != textureOf.end()) return found->second;
    auto image = readImage(path);
    if (!image) return std::nullopt;
    t.images.push_back({{"bufferView", b.addBytes(image->first)}, {"mimeType", image->second}});
    const int index = static_cast<int>(t.textures.size());
    t.textures.push_back({{"source", static_cast<int>(t.images.size()) - 1}, {"sampler", 0}});
    textureOf.emplace(path, index);
    return index;
  };
  const std::vector<Material> list = materials.empty() ? std::vector<Material>{Material{}} : materials;
  for (const Material& m : list) {
    const auto base = texture(m.diffuseTexture), normal = texture(m.normalMap);
    // A textured OBJ material's colour is its texture's: the factor is white then.
    const Eigen::Vector3d factor = base ? Eigen::Vector3d(1, 1, 1) : m.diffuse;
    Json pbr = {{"baseColorFactor", {factor.x(), factor.y(), factor.z(), 1.0}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 0.8}};
    if (base) pbr["baseColorTexture"] = {{"index", *base}};
    Json material = Json::object();
    if (!m.name.empty()) material["name"] = m.name;
    material["pbrMetallicRoughness"] = pbr;
    if (normal) material["normalTexture"] = {{"index", *normal}};
    t.materials.push_back(std::move(material));
  }
  return t;
}

// The faces of each material (one group of all faces when the mesh has no per-face materials).
std::vector<std::pair<int, MatX3i>> facesByMaterial(const Mesh& mesh) {
  const int count = static_cast<int>(mesh.materials.size());
  if (count == 0 || mesh.faceMaterial.size() != mesh.F.rows()) return {{0, mesh.F}};
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(count));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    lists[static_cast<std::size_t>(std::clamp(mesh.faceMaterial(f), 0, count - 1))].push_back(static_cast<int>(f));
  std::vector<std::pair<int, MatX3i>> groups;
  for (int m = 0; m < count; ++m) {
    const std::vector<int>& list = lists[static_cast<std::size_t>(m)];
    if (list.empty()) continue;
    MatX3i F(static_cast<Eigen::Index>(list.size()), 3);
    for (std::size_t i = 0; i < list.size(); ++i) F.row(static_cast<Eigen::Index>(i)) = mesh.F.row(list[i]);
    groups.emplace_back(m, std::move(F));
  }
  return groups;
}

} // namespace

std::string encodeGltf(const Mesh& mesh, const std::vector<GltfMorphTarget>& targets, bool binary,
                       Progress& progress, double sequenceSeconds) {
  Builder b(progress);
  Json attributes = Json::object();
  attributes["POSITION"] = b.addFloats(mesh.V, 3, "VEC3", true);
  const MatX3d N = mesh.hasNormals() ? mesh.N : vertexNormals(mesh.V, mesh.F);
  attributes["NORMAL"] = b.addFloats(N, 3, "VEC3", false);
  if (mesh.hasUV()) {
    MatX2d uv = mesh.UV;
    uv.col(1) = (1.0 - uv.col(1).array()).matrix();  // glTF's v axis points down
    attributes["TEXCOORD_0"] = b.addFloats(uv, 2, "VEC2", false);
  }
  if (mesh.hasTangents()) attributes["TANGENT"] = b.addFloats(mesh.T, 4, "VEC4", false);
  Json primitive = {{"attributes", attributes}, {"mode", 4}};
  Json meshJson = Json::object();
  if (!targets.empty()) {
    Json targetList = Json::array(), weights = Json::array(), names = Json::array();
    for (const auto& t : targets) {
      Json tj = Json::object();
      tj["POSITION"] = b.addFloats(t.positionDelta, 3, "VEC3", true);
      if (t.normalDelta.rows() == t.positionDelta.rows() && t.normalDelta.rows() > 0)
        tj["NORMAL"] = b.addFloats(t.normalDelta, 3, "VEC3", false);
      targetList.push_back(std::move(tj));
      weights.push_back(0.0);
      names.push_back(t.name);
    }
    primitive["targets"] = targetList;
    meshJson["weights"] = weights;
    meshJson["extras"] = {{"targetNames", names}};
  }
  meshJson["name"] = mesh.name.empty() ? std::string("mesh") : mesh.name;
  const bool animate = sequenceSeconds > 0 && !targets.empty();
  const Json animation = animate ? sequenceAnimation(b, static_cast<int>(targets.size()), sequenceSeconds) : Json();

  // One primitive per material, sharing the attributes and the morph targets.
  Json primitives = Json::array();
  for (const auto& [material, F] : facesByMaterial(mesh)) {
    Json p = primitive;
    p["indices"] = b.addIndices(F);
    p["material"] = material;
    primitives.push_back(std::move(p));
  }
  meshJson["primitives"] = primitives;
  MaterialTables tables = materialTables(b, mesh.materials);

  while (b.buffer().size() % 4) b.buffer() += '\0';
  Json bufferJson = {{"byteLength", b.buffer().size()}};
  // The embedded buffer is spliced into the dumped text below: base64 needs no escaping, and the
  // JSON writer would otherwise copy and scan megabytes without a chance to poll for a cancel.
  const std::string uriPlaceholder = "spheremorph-buffer-uri";
  if (!binary) bufferJson["uri"] = uriPlaceholder;

  const Json scene = {{"nodes", Json::array({0})}}, node = {{"mesh", 0}};
  Json doc = {{"asset", {{"version", "2.0"}, {"generator", "Spheremorph"}}},
              {"scene", 0},
              {"scenes", Json::array({scene})},
              {"nodes", Json::array({node})},
              {"meshes", Json::array({meshJson})},
              {"materials", tables.materials},
              {"buffers", Json::array({bufferJson})},
              {"bufferViews", b.views()},
              {"accessors", b.accessors()}};
  if (animate) doc["animations"] = Json::array({animation});
  if (!tables.images.empty()) {
    const Json sampler = {{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}};
    doc["images"] = tables.images;
    doc["textures"] = tables.textures;
    doc["samplers"] = Json::array({sampler});
  }
  std::string json = jsonText(doc, binary ? 0 : 2);
  if (!binary) {
    // The last occurrence: "buffers" is written after "meshes", where a name could hold the same text.
    const std::size_t at = json.rfind(uriPlaceholder);
    json.replace(at, uriPlaceholder.size(), "data:application/octet-stream;base64," + base64(b.buffer(), progress));
    return json;
  }

  while (json.size() % 4) json += ' ';
  std::string out;
  auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.buffer().size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534A);  // "JSON"
  out += json;
  u32(static_cast<std::uint32_t>(b.buffer().size()));
  u32(0x004E4942);  // "BIN\0"
  out += b.buffer();
  return out;
}

} // namespace spheremorph::core
