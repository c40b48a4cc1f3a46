#include "core/common/progress.h"
#include "core/common/status.h"

namespace spheremorph::core {

Progress& nullProgress() {
  static Progress instance;
  return instance;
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
