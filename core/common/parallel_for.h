#pragma once
// A minimal parallel loop for the few stages whose independent pieces are worth two cores.
#include <functional>

namespace spheremorph::core {

// Threads worth using for parallel loops on this machine: its hardware threads, at least 1, at most cap.
int parallelThreads(int cap = 8);

// Runs body(index, worker) once for every index in [0, count), on `threads` threads: worker 0 is
// the calling thread (the only one that may report progress), the others are started here and
// joined before returning. Indices are handed out in increasing order as threads become free. The
// first exception a body throws is rethrown once every thread has stopped; the remaining indices
// are then skipped.
void parallelFor(int count, int threads, const std::function<void(int index, int worker)>& body);

} // namespace spheremorph::core
