#include "core/common/json.h"

#include "core/common/status.h"

namespace spheremorph::core {

std::string jsonText(const Json& value, int indent) {
  if (indent <= 0) return value.dump(-1, ' ', false, Json::error_handler_t::replace);
  return value.dump(indent, ' ', false, Json::error_handler_t::replace) + "\n";
}

Json parseJson(const std::string& text) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 5: ...".
    const std::string what = e.what();
    const std::size_t id = what.find("] ");
    throw Error(Status::BadInput, "invalid JSON: " + what.substr(id == std::string::npos ? 0 : id + 2));
  }
}

Json jsonVector(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

} // namespace spheremorph::core
