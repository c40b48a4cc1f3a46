#include "core/features/feature_pairs.h"

#include "core/common/status.h"
#include "core/io/save_mesh.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace spheremorph::core {

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Status::BadInput, path + ": cannot be opened for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw Error(Status::BadInput, file + ":line " + std::to_string(line) + ": " + what);
}

// A whole field as a non-negative int, or false.
bool parseIndex(const std::string& field, int& out) {
  const std::string t = trim(field);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && out >= 0;
}

bool parseDouble(const std::string& field, double& out) {
  const std::string t = trim(field);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(out);
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  if (!cur.empty()) lines.push_back(cur);
  return lines;
}

// Splits a CSV line; fields may be "quoted" with "" for a quote. Returns false when a quote is open.
bool splitCsv(const std::string& line, std::vector<std::string>& fields) {
  fields.assign(1, {});
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"' && trim(fields.back()).empty()) {
      fields.back().clear();
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return !quoted;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos && trim(s) == s) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n' || c == '\r') c = ' ';
    out += c;
    if (c == '"') out += '"';
  }
  return out + "\"";
}

void checkRange(const std::string& file, int line, const char* which, int index, int count) {
  if (count >= 0 && index >= count)
    fail(file, line, std::string("vertex ") + std::to_string(index) + " of model " + which +
                         " does not exist (the model has " + std::to_string(count) + " vertices)");
}

// A header names its columns: its first two fields begin with a letter (so "a,b" or "A, B" are
// headers, while a mistyped first pair such as "x,3" is still reported).
bool looksLikeHeader(const std::vector<std::string>& fields) {
  if (fields.size() < 2) return false;
  for (int k = 0; k < 2; ++k) {
    const std::string v = trim(fields[static_cast<std::size_t>(k)]);
    if (v.empty() || !std::isalpha(static_cast<unsigned char>(v[0]))) return false;
  }
  return true;
}

} // namespace

const char* autoPairMethodName(AutoPairMethod method) {
  return method == AutoPairMethod::Extremities ? "extremities" : "feature-points";
}

bool parseAutoPairMethod(const std::string& name, AutoPairMethod& method) {
  for (auto m : {AutoPairMethod::Extremities, AutoPairMethod::FeaturePoints})
    if (name == autoPairMethodName(m)) {
      method = m;
      return true;
    }
  return false;
}

int FeaturePairs::enabledCount() const {
  return static_cast<int>(std::count_if(pairs.begin(), pairs.end(), [](const FeaturePair& p) { return p.enabled; }));
}

const char* pairOriginName(PairOrigin origin) { return origin == PairOrigin::Auto ? "auto" : "manual"; }

std::string pairsToCsv(const FeaturePairs& pairs) {
  std::string out = "a_vertex,b_vertex,name,origin,enabled\n";
  for (const FeaturePair& p : pairs.pairs)
    out += std::to_string(p.a) + "," + std::to_string(p.b) + "," + csvField(p.name) + "," + pairOriginName(p.origin) +
           "," + (p.enabled ? "1" : "0") + "\n";
  return out;
}

void writePairsCsv(const FeaturePairs& pairs, const std::string& path) { writeFileAtomically(path, pairsToCsv(pairs)); }

FeaturePairs parsePairsCsv(const std::string& text, const std::string& fileName, int vertexCountA, int vertexCountB) {
  FeaturePairs out;
  const std::vector<std::string> lines = splitLines(text);
  std::vector<std::string> f;
  bool sawData = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int ln = static_cast<int>(i) + 1;
    const std::string line = trim(lines[i]);
    if (line.empty() || line[0] == '#') continue;
    if (!splitCsv(line, f)) fail(fileName, ln, "unterminated quote");
    if (!sawData && looksLikeHeader(f)) {  // the header line, ours (a_vertex,b_vertex,...) or another's
      sawData = true;
      continue;
    }
    sawData = true;
    if (f.size() < 2 || f.size() > 5)
      fail(fileName, ln, "expected a_vertex,b_vertex[,name[,origin[,enabled]]], got " + std::to_string(f.size()) + " field(s)");
    FeaturePair p;
    if (!parseIndex(f[0], p.a)) fail(fileName, ln, "a_vertex '" + trim(f[0]) + "' is not a non-negative integer");
    if (!parseIndex(f[1], p.b)) fail(fileName, ln, "b_vertex '" + trim(f[1]) + "' is not a non-negative integer");
    checkRange(fileName, ln, "A", p.a, vertexCountA);
    checkRange(fileName, ln, "B", p.b, vertexCountB);
    if (f.size() > 2) p.name = trim(f[2]);
    if (f.size() > 3) {
      const std::string o = trim(f[3]);
      if (o == "auto") p.origin = PairOrigin::Auto;
      else if (o == "manual" || o.empty()) p.origin = PairOrigin::Manual;
      else fail(fileName, ln, "origin '" + o + "' is neither 'auto' nor 'manual'");
    }
    if (f.size() > 4) {
      const std::string e = trim(f[4]);
      if (e == "1" || e == "true" || e.empty()) p.enabled = true;
      else if (e == "0" || e == "false") p.enabled = false;
      else fail(fileName, ln, "enabled '" + e + "' is not 1, 0, true or false");
    }
    out.pairs.push_back(p);
  }
  return out;
}

FeaturePairs readPairsCsv(const std::string& path, int vertexCountA, int vertexCountB) {
  return parsePairsCsv(readText(path), path, vertexCountA, vertexCountB);
}

std::vector<PickedPoint> parsePickedPoints(const std::string& input, const std::string& fileName) {
  // Blank out comments, keeping newlines so line numbers stay right.
  std::string text = input;
  for (std::size_t c = text.find("<!--"); c != std::string::npos; c = text.find("<!--", c)) {
    const std::size_t e = text.find("-->", c + 4);
    const std::size_t stop = e == std::string::npos ? text.size() : e + 3;
    for (std::size_t i = c; i < stop; ++i)
      if (text[i] != '\n') text[i] = ' ';
    c = stop;
  }
  auto lineAt = [&](std::size_t pos) { return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n')); };
  std::vector<PickedPoint> out;
  std::size_t pos = 0;
  while ((pos = text.find("<point", pos)) != std::string::npos) {
    const std::size_t after = pos + 6;
    if (after < text.size() && !std::isspace(static_cast<unsigned char>(text[after])) && text[after] != '/' &&
        text[after] != '>') {
      pos = after;  // e.g. <pointset>: not a point element
      continue;
    }
    const int ln = lineAt(pos);
    const std::size_t end = text.find('>', after);
    if (end == std::string::npos) fail(fileName, ln, "<point> element is not closed with '>'");
    const std::string body = text.substr(after, end - after);
    std::map<std::string, std::string> attr;
    std::size_t i = 0;
    while (i < body.size()) {
      while (i < body.size() && (std::isspace(static_cast<unsigned char>(body[i])) || body[i] == '/')) ++i;
      if (i >= body.size()) break;
      const std::size_t eq = body.find('=', i);
      if (eq == std::string::npos) fail(fileName, ln, "attribute '" + trim(body.substr(i)) + "' has no value");
      const std::string key = trim(body.substr(i, eq - i));
      std::size_t q = eq + 1;
      while (q < body.size() && std::isspace(static_cast<unsigned char>(body[q]))) ++q;
      if (q >= body.size() || (body[q] != '"' && body[q] != '\''))
        fail(fileName, ln, "the value of attribute '" + key + "' is not quoted");
      const std::size_t close = body.find(body[q], q + 1);
      if (close == std::string::npos) fail(fileName, ln, "the value of attribute '" + key + "' is not closed");
      attr[key] = body.substr(q + 1, close - q - 1);
      i = close + 1;
    }
    PickedPoint p;
    p.line = ln;
    for (int k = 0; k < 3; ++k) {
      const std::string key(1, "xyz"[k]);
      auto it = attr.find(key);
      if (it == attr.end()) fail(fileName, ln, "<point> has no " + key + " coordinate");
      if (!parseDouble(it->second, p.position(k)))
        fail(fileName, ln, "coordinate " + key + "='" + it->second + "' is not a finite number");
    }
    if (auto it = attr.find("name"); it != attr.end()) p.name = trim(it->second);
    else p.name = std::to_string(out.size());
    if (auto it = attr.find("active"); it != attr.end()) {
      const std::string a = trim(it->second);
      if (a != "0" && a != "1") fail(fileName, ln, "active='" + a + "' is neither 0 nor 1");
      p.active = a == "1";
    }
    out.push_back(p);
    pos = end;
  }
  if (out.empty()) fail(fileName, lineAt(text.size()), "no <point .../> elements: not a MeshLab picked-points file");
  return out;
}

std::vector<PickedPoint> readPickedPoints(const std::string& path) { return parsePickedPoints(readText(path), path); }

int nearestVertex(const Mesh& mesh, const Eigen::Vector3d& p) {
  int best = -1;
  double bestD = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const double d = (mesh.V.row(v).transpose() - p).squaredNorm();
    if (best < 0 || d < bestD) {
      best = v;
      bestD = d;
    }
  }
  return best;
}

FeaturePairs pairPickedPoints(const std::vector<PickedPoint>& a, const Mesh& meshA, const std::vector<PickedPoint>& b,
                              const Mesh& meshB) {
  FeaturePairs out;
  std::map<std::string, const PickedPoint*> byName;
  for (const PickedPoint& q : b) byName.emplace(q.name, &q);
  for (const PickedPoint& p : a) {
    auto it = byName.find(p.name);
    if (it == byName.end()) continue;
    FeaturePair pair;
    pair.a = nearestVertex(meshA, p.position);
    pair.b = nearestVertex(meshB, it->second->position);
    pair.origin = PairOrigin::Manual;
    pair.enabled = p.active && it->second->active;
    pair.name = p.name;
    if (pair.a >= 0 && pair.b >= 0) out.pairs.push_back(pair);
  }
  return out;
}

std::vector<int> parseLandmarkIndices(const std::string& text, const std::string& fileName, int vertexCount) {
  std::vector<int> out;
  const std::vector<std::string> lines = splitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int ln = static_cast<int>(i) + 1;
    std::string line = trim(lines[i]);
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("lk", 0) == 0 && line.size() > 2 && std::isspace(static_cast<unsigned char>(line[2])))
      line = trim(line.substr(2));
    int v = -1;
    if (!parseIndex(line, v)) fail(fileName, ln, "'" + trim(lines[i]) + "' is not a vertex index (N or 'lk N')");
    if (vertexCount >= 0 && v >= vertexCount)
      fail(fileName, ln, "vertex " + std::to_string(v) + " does not exist (the model has " + std::to_string(vertexCount) + " vertices)");
    out.push_back(v);
  }
  if (out.empty()) fail(fileName, static_cast<int>(lines.size()), "no landmark indices in the file");
  return out;
}

std::vector<int> readLandmarkIndices(const std::string& path, int vertexCount) {
  return parseLandmarkIndices(readText(path), path, vertexCount);
}

FeaturePairs importLandmarks(const std::string& fileA, const Mesh& meshA, const std::string& fileB, const Mesh& meshB) {
  auto isPp = [](const std::string& p) {
    std::string e = std::filesystem::path(p).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e == ".pp";
  };
  if (isPp(fileA) != isPp(fileB))
    throw Error(Status::BadInput, fileA + ", " + fileB + ": both landmark files must be of the same kind (.pp or index lists)");
  if (isPp(fileA)) {
    FeaturePairs p = pairPickedPoints(readPickedPoints(fileA), meshA, readPickedPoints(fileB), meshB);
    if (p.pairs.empty())
      throw Error(Status::BadInput, fileA + ", " + fileB + ": no picked point of one file has a namesake in the other");
    return p;
  }
  const std::vector<int> a = readLandmarkIndices(fileA, meshA.vertexCount());
  const std::vector<int> b = readLandmarkIndices(fileB, meshB.vertexCount());
  if (a.size() != b.size())
    throw Error(Status::BadInput, fileA + " lists " + std::to_string(a.size()) + " landmarks but " + fileB + " lists " +
                                      std::to_string(b.size()) + "; index lists are paired by order and must have the same length");
  FeaturePairs out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    FeaturePair p;
    p.a = a[i];
    p.b = b[i];
    p.origin = PairOrigin::Manual;
    p.name = "lk" + std::to_string(i + 1);
    out.pairs.push_back(p);
  }
  return out;
}

} // namespace spheremorph::core
