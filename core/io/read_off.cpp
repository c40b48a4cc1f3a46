#include "core/common/status.h"
#include "core/io/polygon_soup.h"

#include <charconv>
#include <sstream>

namespace spheremorph::core {

namespace {

// Splits the text into lines with comments removed and blank lines skipped.
std::vector<std::string_view> contentLines(const std::string& text) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (!line.empty()) lines.push_back(line);
    pos = end + 1;
  }
  return lines;
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parseDouble(std::string_view s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parseInt(std::string_view s, long long& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

[[noreturn]] void fail(const std::string& what) { throw Error(Status::BadInput, what); }

} // namespace

PolygonSoup readOff(const std::string& path) {
  const std::string text = readFileBytes(path);
  if (text.empty()) fail("the file is empty");
  const auto lines = contentLines(text);
  if (lines.empty()) fail("the file holds only comments or blank lines");

  std::size_t li = 0;
  auto head = tokens(lines[li]);
  std::string_view magic = head[0];
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
    fail("not an OFF file (it does not start with OFF)");
  if (magic.find('4') != std::string_view::npos || magic.find('n') != std::string_view::npos)
    fail("only 3-D OFF files are supported (found " + std::string(magic) + ")");
  const bool hasNormals = magic.find('N') != std::string_view::npos;
  std::vector<std::string_view> counts(head.begin() + 1, head.end());
  if (counts.empty()) {
    if (++li >= lines.size()) fail("the file ends after its header (no vertex and face counts)");
    counts = tokens(lines[li]);
  }
  long long nv = 0, nf = 0;
  if (counts.size() < 2 || !parseInt(counts[0], nv) || !parseInt(counts[1], nf))
    fail("the header's vertex and face counts are missing or not numbers");
  if (nv < 0 || nf < 0) fail("the header's vertex or face count is negative");
  const long long available = static_cast<long long>(lines.size() - li - 1);
  if (nv > available) fail("the file is truncated in the vertex list (header says " + std::to_string(nv) +
                           " vertices, the file has only " + std::to_string(available) + " more lines)");
  if (nf > available - nv)  // (not nv + nf > available: that overflows for absurd counts)
    fail("the file is truncated in the face list (header says " + std::to_string(nf) + " faces, found " +
         std::to_string(available - nv) + ")");

  PolygonSoup soup;
  soup.positions.reserve(static_cast<std::size_t>(nv));
  if (hasNormals) soup.normals.reserve(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i) {
    const auto t = tokens(lines[++li]);
    Eigen::Vector3d p;
    if (t.size() < 3 || !parseDouble(t[0], p.x()) || !parseDouble(t[1], p.y()) || !parseDouble(t[2], p.z()))
      fail("vertex " + std::to_string(i) + " does not have three numeric coordinates");
    soup.positions.push_back(p);
    if (hasNormals) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if (t.size() >= 6) {
        parseDouble(t[3], n.x());
        parseDouble(t[4], n.y());
        parseDouble(t[5], n.z());
      }
      soup.normals.push_back(n);
    }
  }
  soup.polygons.reserve(static_cast<std::size_t>(nf));
  for (long long i = 0; i < nf; ++i) {
    const auto t = tokens(lines[++li]);
    long long n = 0;
    if (t.empty() || !parseInt(t[0], n)) fail("face " + std::to_string(i) + " does not start with its vertex count");
    if (n < 3) fail("face " + std::to_string(i) + " has " + std::to_string(n) + " vertices (a face needs at least 3)");
    if (static_cast<long long>(t.size()) - 1 < n)
      fail("face " + std::to_string(i) + " lists fewer vertex indices than its count " + std::to_string(n));
    std::vector<long long> poly(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k)
      if (!parseInt(t[static_cast<std::size_t>(k + 1)], poly[static_cast<std::size_t>(k)]))
        fail("face " + std::to_string(i) + " has a vertex index that is not an integer");
    soup.polygons.push_back(std::move(poly));
  }
  return soup;
}

} // namespace spheremorph::core
