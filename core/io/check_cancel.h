#pragma once
// A cancel check cheap enough to call on every row of a long write or encoding.
#include "core/common/progress.h"
#include "core/common/status.h"

#include <cstddef>

namespace spheremorph::core {

// Throws Error(Status::Cancelled, message) if the user cancelled; asks `progress` only on every
// 4096th step, so that a loop over rows can call it on each row.
inline void checkCancel(Progress& progress, std::size_t step, const char* message) {
  if ((step & 4095) == 0 && progress.cancelled()) throw Error(Status::Cancelled, message);
}

} // namespace spheremorph::core
