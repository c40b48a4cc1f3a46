// VRML 1.0 / 2.0 reader for the subset that carries geometry: IndexedFaceSet with Coordinate
// (or VRML 1.0 Coordinate3), optional TextureCoordinate and Normal. Assimp 5.2 reads neither.
#include "core/common/status.h"
#include "core/io/polygon_soup.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iterator>

namespace spheremorph::core {

namespace {

[[noreturn]] void fail(const std::string& what) { throw Error(Status::BadInput, what); }

class Tokenizer {
public:
  explicit Tokenizer(const std::string& s) : s_(s) {}
  // Next token: a word/number, or one of "{ } [ ]"; empty at the end.
  std::string_view next() {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
        ++pos_;
      } else {
        break;
      }
    }
    if (pos_ >= s_.size()) return {};
    const char c = s_[pos_];
    if (c == '{' || c == '}' || c == '[' || c == ']') return std::string_view(s_.data() + pos_++, 1);
    if (c == '"') {
      const std::size_t start = pos_++;
      while (pos_ < s_.size() && s_[pos_] != '"') ++pos_;
      if (pos_ < s_.size()) ++pos_;
      return std::string_view(s_.data() + start, pos_ - start);
    }
    const std::size_t start = pos_;
    while (pos_ < s_.size()) {
      const char d = s_[pos_];
      if (std::isspace(static_cast<unsigned char>(d)) || d == ',' || d == '{' || d == '}' || d == '[' ||
          d == ']' || d == '#')
        break;
      ++pos_;
    }
    return std::string_view(s_.data() + start, pos_ - start);
  }

private:
  const std::string& s_;
  std::size_t pos_ = 0;
};

bool toNumber(std::string_view t, double& out) {
  std::string tmp(t);
  char* end = nullptr;
  out = std::strtod(tmp.c_str(), &end);
  return end != tmp.c_str() && *end == '\0';
}

// Reads "[ n n n ... ]" after the opening bracket has been consumed.
std::vector<double> readNumberList(Tokenizer& tok, const char* what) {
  std::vector<double> values;
  while (true) {
    const std::string_view t = tok.next();
    if (t.empty()) fail(std::string("the file ends inside a ") + what + " list");
    if (t == "]") break;
    double v = 0;
    if (!toNumber(t, v)) fail(std::string("a value in a ") + what + " list is not a number ('" + std::string(t) + "')");
    values.push_back(v);
  }
  return values;
}

// An index list entry as an integer; NaN, 1e300 or 2.5 are errors (their conversion is undefined).
long long toIndex(double v, const char* what) {
  if (!(std::fabs(v) < 1e15) || v != std::floor(v))
    fail(std::string("a value in a ") + what + " list is not an integer index");
  return static_cast<long long>(v);
}

struct FaceSet {
  std::vector<double> coordIndex, texCoordIndex;
  std::vector<double> points, texPoints, normals;
  bool hasOwnCoords = false;
};

} // namespace

PolygonSoup readVrml(const std::string& path) {
  const std::string text = readFileBytes(path);
  if (text.empty()) fail("the file is empty");
  if (text.rfind("#VRML", 0) != 0) fail("not a VRML file (it does not start with #VRML)");

  Tokenizer tok(text);
  std::vector<std::string> stack;  // node types of the open { } blocks
  std::vector<FaceSet> open;       // IndexedFaceSets being read
  std::vector<double> lastCoordinate3;  // VRML 1.0: coordinates in scope
  std::vector<double> lastTexture2;
  std::string previous;
  PolygonSoup soup;
  bool textureSkipped = false;

  // VRML 1.0 face sets share the Coordinate3 in scope: its points are added once, not once per set
  // (thousands of small sets over one big point list would otherwise multiply memory).
  long long sharedBase = -1;  // where lastCoordinate3's points start in soup.positions; -1: not added
  auto emit = [&](FaceSet& fs) {
    if (fs.coordIndex.empty()) return;  // no faces: its points are not needed
    const bool shared = !fs.hasOwnCoords;
    const std::vector<double>& pts = shared ? lastCoordinate3 : fs.points;
    if (pts.size() % 3 != 0) fail("a Coordinate point list does not hold whole xyz triples");
    const long long n = static_cast<long long>(pts.size() / 3);
    long long base = shared ? sharedBase : -1;
    if (base < 0) {
      base = static_cast<long long>(soup.positions.size());
      for (long long i = 0; i < n; ++i)
        soup.positions.emplace_back(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]);
      if (shared) sharedBase = base;
    }
    std::vector<long long> poly;
    const std::vector<double>& tex = fs.texPoints.empty() ? lastTexture2 : fs.texPoints;
    const bool useTex = !tex.empty() && tex.size() % 2 == 0;
    if (useTex) soup.uvs.resize(soup.positions.size(), Eigen::Vector2d::Zero());
    for (std::size_t i = 0; i <= fs.coordIndex.size(); ++i) {
      const bool end = i == fs.coordIndex.size() || toIndex(fs.coordIndex[i], "coordIndex") < 0;
      if (end) {
        if (!poly.empty()) {
          if (poly.size() < 3) fail("an IndexedFaceSet face has fewer than 3 vertices");
          std::vector<long long> shifted;
          for (long long v : poly) {
            if (v >= n)
              fail("an IndexedFaceSet face refers to point " + std::to_string(v) + " but its Coordinate has only " +
                   std::to_string(n) + " points");
            shifted.push_back(v + base);
          }
          soup.polygons.push_back(std::move(shifted));
        }
        poly.clear();
        continue;
      }
      const long long v = toIndex(fs.coordIndex[i], "coordIndex");
      poly.push_back(v);
      if (useTex && v >= 0 && v < n) {
        const long long t = fs.texCoordIndex.size() == fs.coordIndex.size() ? toIndex(fs.texCoordIndex[i], "texCoordIndex") : v;
        if (t >= 0 && 2 * t + 1 < static_cast<long long>(tex.size()))
          soup.uvs[static_cast<std::size_t>(base + v)] = Eigen::Vector2d(tex[2 * t], tex[2 * t + 1]);
      }
    }
  };

  while (true) {
    const std::string_view t = tok.next();
    if (t.empty()) break;
    if (t == "{") {
      stack.push_back(previous);
      if (previous == "IndexedFaceSet") open.emplace_back();
      previous.clear();
      continue;
    }
    if (t == "}") {
      if (stack.empty()) fail("unbalanced '}' in the file");
      if (stack.back() == "IndexedFaceSet") {
        emit(open.back());
        open.pop_back();
      }
      stack.pop_back();
      previous.clear();
      continue;
    }
    if (t == "]") continue;  // end of a node list such as children [ ... ]
    if (t == "[") {
      const std::string field = previous;
      static const char* numeric[] = {"point", "coordIndex", "texCoordIndex", "vector", "normalIndex",
                                      "color", "colorIndex", "materialIndex"};
      if (std::find(std::begin(numeric), std::end(numeric), field) == std::end(numeric)) {
        previous.clear();  // a list of nodes or strings: its contents are read as usual
        continue;
      }
      const std::string node = stack.empty() ? std::string() : stack.back();
      std::vector<double> values = readNumberList(tok, field.empty() ? "value" : field.c_str());
      if (field == "point" && (node == "Coordinate" || node == "Coordinate3")) {
        if (!open.empty()) {
          open.back().points = std::move(values);
          open.back().hasOwnCoords = true;
        } else {
          lastCoordinate3 = std::move(values);
          sharedBase = -1;
        }
      } else if (field == "point" && (node == "TextureCoordinate" || node == "TextureCoordinate2")) {
        if (!open.empty()) open.back().texPoints = std::move(values);
        else lastTexture2 = std::move(values);
      } else if (field == "coordIndex" && !open.empty()) {
        open.back().coordIndex = std::move(values);
      } else if (field == "texCoordIndex" && !open.empty()) {
        open.back().texCoordIndex = std::move(values);
      }
      previous.clear();
      continue;
    }
    if (t == "ImageTexture" || t == "Texture2") textureSkipped = true;
    // DEF name Node / USE name: keep the node type as "previous".
    if (previous == "DEF") {
      previous.clear();
      continue;  // the name; the node type follows
    }
    previous = std::string(t);
  }
  if (!stack.empty()) fail("the file ends inside a node (missing '}')");
  if (soup.polygons.empty()) fail("the VRML file contains no IndexedFaceSet geometry");
  if (textureSkipped) soup.notes.push_back("VRML textures are not loaded; only geometry and texture coordinates");
  return soup;
}

} // namespace spheremorph::core
