#include "core/common/progress.h"
#include "core/common/status.h"

namespace spheremorph::core {

Progress& nullProgress() {
  static Progress instance;
  return instance;
}

std::string outOfMemoryMessage(const std::string& doing) {
  return doing + ": out of memory: the models need more memory than this process may use; simplify them "
                 "(fewer faces) or free memory (a limit set with ulimit -v also counts)";
}

const char* statusName(Status status) {
  switch (status) {
  case Status::Ok: return "ok";
  case Status::BadInput: return "bad input";
  case Status::Failed: return "failed";
  case Status::Cancelled: return "cancelled";
  }
  return "unknown";
}

} // namespace spheremorph::core
