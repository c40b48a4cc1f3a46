#pragma once
// JSON for reports (CLI --json files, benchmark output), glTF and project files: nlohmann-json.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

namespace spheremorph::core {

// A JSON value. Objects keep their keys in insertion order so reports read naturally.
using Json = nlohmann::ordered_json;

// `value` as text: indent > 0 pretty-prints with a final newline, otherwise one line. Non-finite
// numbers become null; bytes that are not UTF-8 become U+FFFD.
std::string jsonText(const Json& value, int indent = 2);
// [x, y, z].
Json jsonVector(const Eigen::Vector3d& v);
// Parses JSON text; throws Error(BadInput) with the line and column of the first problem.
Json parseJson(const std::string& text);

} // namespace spheremorph::core
