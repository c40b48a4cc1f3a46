#pragma once
// 64-bit FNV-1a hashing of bytes, numbers, strings and Eigen matrices: the sphere cache's file
// names and the pipeline's stage keys.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace spheremorph::core {

// Accumulates a 64-bit FNV-1a hash; add() calls chain, key() reads the result.
class Hasher {
public:
  // Adds `n` raw bytes.
  Hasher& bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ull;
    }
    return *this;
  }
  // Adds a number or an enum by its bytes.
  template <class T, class = std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>>>
  Hasher& add(T value) {
    return bytes(&value, sizeof value);
  }
  // Adds a string with its length (so "ab","c" and "a","bc" differ).
  Hasher& add(std::string_view s) {
    add(static_cast<std::uint64_t>(s.size()));
    return bytes(s.data(), s.size());
  }
  // Adds a string literal (a domain tag) like a string.
  Hasher& add(const char* s) { return add(std::string_view(s)); }
  // Adds a dense Eigen matrix: its size, then its coefficients in storage order.
  template <class Derived>
  Hasher& add(const Eigen::PlainObjectBase<Derived>& m) {
    add(static_cast<std::int64_t>(m.rows())).add(static_cast<std::int64_t>(m.cols()));
    return bytes(m.data(), sizeof(typename Derived::Scalar) * static_cast<std::size_t>(m.size()));
  }
  // The hash of everything added so far.
  [[nodiscard]] std::uint64_t key() const { return h_; }

private:
  std::uint64_t h_ = 1469598103934665603ull;
};

} // namespace spheremorph::core
