#pragma once
// A small JSON value for reports (CLI --json files, benchmark output): build, serialise, parse.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace spheremorph::core {

// A JSON value. Objects keep their keys in insertion order so reports read naturally.
class Json {
public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;  // null
  Json(std::nullptr_t) {}
  Json(bool b) : v_(b) {}
  Json(int i) : v_(static_cast<double>(i)) {}
  Json(long i) : v_(static_cast<double>(i)) {}
  Json(long long i) : v_(static_cast<double>(i)) {}
  Json(unsigned long i) : v_(static_cast<double>(i)) {}
  Json(double d) : v_(d) {}
  Json(const char* s) : v_(std::string(s)) {}
  Json(std::string s) : v_(std::move(s)) {}
  Json(Array a) : v_(std::move(a)) {}

  // An empty object / array.
  static Json object() { Json j; j.v_ = Object{}; return j; }
  static Json array() { Json j; j.v_ = Array{}; return j; }

  // Sets (or replaces) key in an object; returns *this for chaining.
  Json& set(const std::string& key, Json value);
  // Appends to an array.
  Json& push(Json value);
  // The member named key, or nullptr (objects only).
  [[nodiscard]] const Json* find(const std::string& key) const;
  // The member named key; throws std::out_of_range when absent.
  [[nodiscard]] const Json& at(const std::string& key) const;

  [[nodiscard]] bool isNull() const { return std::holds_alternative<std::monostate>(v_); }
  [[nodiscard]] bool isBool() const { return std::holds_alternative<bool>(v_); }
  [[nodiscard]] bool isNumber() const { return std::holds_alternative<double>(v_); }
  [[nodiscard]] bool isString() const { return std::holds_alternative<std::string>(v_); }
  [[nodiscard]] bool isArray() const { return std::holds_alternative<Array>(v_); }
  [[nodiscard]] bool isObject() const { return std::holds_alternative<Object>(v_); }
  [[nodiscard]] bool asBool() const { return std::get<bool>(v_); }
  [[nodiscard]] double asNumber() const { return std::get<double>(v_); }
  [[nodiscard]] const std::string& asString() const { return std::get<std::string>(v_); }
  [[nodiscard]] const Array& asArray() const { return std::get<Array>(v_); }
  [[nodiscard]] const Object& asObject() const { return std::get<Object>(v_); }

  // Serialises; indent > 0 pretty-prints. Non-finite numbers become null.
  [[nodiscard]] std::string dump(int indent = 2) const;
  // Parses JSON text; throws Error(BadInput) with the position of the first problem.
  static Json parse(const std::string& text);

private:
  void dumpTo(std::string& out, int indent, int depth) const;
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

} // namespace spheremorph::core
