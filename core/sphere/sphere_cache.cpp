#include "core/sphere/sphere_cache.h"

#include "core/common/hash.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace spheremorph::core {

namespace {
constexpr char kMagic[8] = {'S', 'M', 'S', 'P', 'H', 'R', '0', '1'};
} // namespace

std::uint64_t sphereCacheKey(const MatX3d& V, const MatX3i& F, const std::string& salt) {
  // The byte sequence of the first cache format, so existing cache files stay valid.
  Hasher h;
  h.add(static_cast<std::int64_t>(V.rows())).add(static_cast<std::int64_t>(F.rows()));
  h.bytes(V.data(), sizeof(double) * static_cast<std::size_t>(V.size()));
  h.bytes(F.data(), sizeof(int) * static_cast<std::size_t>(F.size()));
  return h.bytes(salt.data(), salt.size()).key();
}

std::string sphereCachePath(const std::string& dir, std::uint64_t key) {
  char name[40];
  std::snprintf(name, sizeof name, "sphere-%016llx.bin", static_cast<unsigned long long>(key));
  return (std::filesystem::path(dir) / name).string();
}

bool loadCachedSphere(const std::string& path, int vertexCount, int faceCount, MatX3d& sphere) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char magic[8];
  std::int64_t sizes[2];
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return false;
  if (!in.read(reinterpret_cast<char*>(sizes), sizeof sizes)) return false;
  if (sizes[0] != vertexCount || sizes[1] != faceCount) return false;
  MatX3d X(vertexCount, 3);
  if (!in.read(reinterpret_cast<char*>(X.data()), static_cast<std::streamsize>(sizeof(double) * X.size()))) return false;
  if (!X.allFinite()) return false;
  sphere = std::move(X);
  return true;
}

bool storeCachedSphere(const std::string& path, const MatX3d& sphere, int faceCount) {
  std::error_code ec;
  const std::filesystem::path target(path);
  std::filesystem::create_directories(target.parent_path(), ec);
  std::random_device rd;
  const std::filesystem::path tmp = target.string() + ".tmp" + std::to_string(rd());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    const std::int64_t sizes[2] = {static_cast<std::int64_t>(sphere.rows()), faceCount};
    out.write(kMagic, 8);
    out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
    out.write(reinterpret_cast<const char*>(sphere.data()), static_cast<std::streamsize>(sizeof(double) * sphere.size()));
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

} // namespace spheremorph::core
