#include "core/common/status.h"
#include "core/io/polygon_soup.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace spheremorph::core {

namespace {

[[noreturn]] void fail(const std::string& what) { throw Error(Status::BadInput, what); }

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parseType(const std::string& s, Type& t) {
  static const std::pair<const char*, Type> names[] = {
      {"char", Type::Int8},     {"int8", Type::Int8},      {"uchar", Type::UInt8},  {"uint8", Type::UInt8},
      {"short", Type::Int16},   {"int16", Type::Int16},    {"ushort", Type::UInt16}, {"uint16", Type::UInt16},
      {"int", Type::Int32},     {"int32", Type::Int32},    {"uint", Type::UInt32},  {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  for (const auto& [n, ty] : names)
    if (s == n) {
      t = ty;
      return true;
    }
  return false;
}

std::size_t typeSize(Type t) {
  switch (t) {
  case Type::Int8: case Type::UInt8: return 1;
  case Type::Int16: case Type::UInt16: return 2;
  case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
  case Type::Float64: return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool isList = false;
  Type countType = Type::UInt8;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLE, BinaryBE };

// Reads values one at a time from the body, in ASCII or binary.
class BodyReader {
public:
  BodyReader(const std::string& data, std::size_t pos, Format format) : d_(data), pos_(pos), format_(format) {}

  double read(Type t, const char* what) {
    if (format_ == Format::Ascii) return readAscii(what);
    const std::size_t n = typeSize(t);
    if (pos_ + n > d_.size()) fail(std::string("the file is truncated in the ") + what + " data");
    unsigned char b[8];
    std::memcpy(b, d_.data() + pos_, n);
    pos_ += n;
    const bool swap = format_ == Format::BinaryBE;
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
    case Type::Int8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case Type::UInt8: return b[0];
    case Type::Int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case Type::UInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case Type::Int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case Type::UInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case Type::Float32: { float v; std::memcpy(&v, b, 4); return v; }
    case Type::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
  [[nodiscard]] std::size_t remaining() const { return d_.size() - pos_; }

private:
  double readAscii(const char* what) {
    while (pos_ < d_.size() && std::isspace(static_cast<unsigned char>(d_[pos_]))) ++pos_;
    if (pos_ >= d_.size()) fail(std::string("the file is truncated in the ") + what + " data");
    const char* start = d_.data() + pos_;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end == start) fail(std::string("a value in the ") + what + " data is not a number");
    pos_ += static_cast<std::size_t>(end - start);
    return v;
  }
  const std::string& d_;
  std::size_t pos_;
  Format format_;
};

} // namespace

PolygonSoup readPly(const std::string& path) {
  const std::string data = readFileBytes(path);
  if (data.empty()) fail("the file is empty");
  if (data.rfind("ply", 0) != 0) fail("not a PLY file (it does not start with 'ply')");
  const std::size_t headerEnd = data.find("end_header");
  if (headerEnd == std::string::npos) fail("the PLY header has no end_header line");
  std::size_t bodyStart = data.find('\n', headerEnd);
  bodyStart = bodyStart == std::string::npos ? data.size() : bodyStart + 1;

  std::istringstream header(data.substr(0, headerEnd));
  std::string line;
  Format format = Format::Ascii;
  bool haveFormat = false;
  std::vector<Element> elements;
  int lineNo = 0;
  while (std::getline(header, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      std::string f;
      ls >> f;
      if (f == "ascii") format = Format::Ascii;
      else if (f == "binary_little_endian") format = Format::BinaryLE;
      else if (f == "binary_big_endian") format = Format::BinaryBE;
      else fail("unknown PLY format '" + f + "'");
      haveFormat = true;
    } else if (word == "element") {
      Element e;
      ls >> e.name >> e.count;
      if (!ls || e.count < 0) fail("header line " + std::to_string(lineNo) + ": malformed element line");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail("header line " + std::to_string(lineNo) + ": property before any element");
      Property p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        if (!parseType(ct, p.countType) || !parseType(it, p.type))
          fail("header line " + std::to_string(lineNo) + ": unknown list type");
        p.isList = true;
      } else {
        if (!parseType(t, p.type)) fail("header line " + std::to_string(lineNo) + ": unknown property type '" + t + "'");
        ls >> p.name;
      }
      elements.back().properties.push_back(p);
    }
  }
  if (!haveFormat) fail("the PLY header has no format line");

  PolygonSoup soup;
  BodyReader body(data, bodyStart, format);
  for (const Element& e : elements) {
    const bool isVertex = e.name == "vertex";
    const bool isFace = e.name == "face";
    const char* what = isVertex ? "vertex" : isFace ? "face" : "other element";
    // Each record needs at least its fixed-size part (binary) or one character per value (ASCII):
    // catch absurd counts before allocating or looping over them.
    std::size_t minRecord = 0;
    for (const auto& p : e.properties)
      minRecord += format == Format::Ascii ? 1 : p.isList ? typeSize(p.countType) : typeSize(p.type);
    if (minRecord > 0 && static_cast<unsigned long long>(e.count) > body.remaining() / minRecord)
      fail(std::string("the file is truncated in the ") + what + " data (header promises " +
           std::to_string(e.count) + " " + e.name + " records)");
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, iu = -1, iv = -1, iface = -1;
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const std::string& n = e.properties[static_cast<std::size_t>(k)].name;
      if (n == "x") ix = k;
      else if (n == "y") iy = k;
      else if (n == "z") iz = k;
      else if (n == "nx") inx = k;
      else if (n == "ny") iny = k;
      else if (n == "nz") inz = k;
      else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") iu = k;
      else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") iv = k;
      else if (n == "vertex_indices" || n == "vertex_index") iface = k;
    }
    if (isVertex && (ix < 0 || iy < 0 || iz < 0)) fail("the vertex element has no x, y, z properties");
    if (isFace && iface < 0) fail("the face element has no vertex_indices list");
    const bool normals = isVertex && inx >= 0 && iny >= 0 && inz >= 0;
    const bool uvs = isVertex && iu >= 0 && iv >= 0;
    if (e.properties.empty()) continue;  // records without properties hold no bytes
    if (isVertex) soup.positions.reserve(static_cast<std::size_t>(e.count));
    if (isFace) soup.polygons.reserve(static_cast<std::size_t>(e.count));
    std::vector<double> scalars(e.properties.size());
    for (long long r = 0; r < e.count; ++r) {
      std::vector<long long> poly;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (p.isList) {
          const double n = body.read(p.countType, what);
          if (!(n >= 0 && n <= 1e6)) fail(std::string("a list in the ") + what + " data has an invalid length");
          const bool keep = isFace && static_cast<int>(k) == iface;
          for (long long j = 0; j < static_cast<long long>(n); ++j) {
            const double idx = body.read(p.type, what);
            if (!keep) continue;
            // (a NaN or 1e300 index would make the conversion undefined)
            if (!(std::fabs(idx) < 1e15) || idx != std::floor(idx))
              fail("a vertex index in the face data is not an integer");
            poly.push_back(static_cast<long long>(idx));
          }
        } else {
          scalars[k] = body.read(p.type, what);
        }
      }
      if (isVertex) {
        soup.positions.emplace_back(scalars[static_cast<std::size_t>(ix)], scalars[static_cast<std::size_t>(iy)],
                                    scalars[static_cast<std::size_t>(iz)]);
        if (normals)
          soup.normals.emplace_back(scalars[static_cast<std::size_t>(inx)], scalars[static_cast<std::size_t>(iny)],
                                    scalars[static_cast<std::size_t>(inz)]);
        if (uvs) soup.uvs.emplace_back(scalars[static_cast<std::size_t>(iu)], scalars[static_cast<std::size_t>(iv)]);
      } else if (isFace) {
        soup.polygons.push_back(std::move(poly));
      }
    }
  }
  return soup;
}

} // namespace spheremorph::core
