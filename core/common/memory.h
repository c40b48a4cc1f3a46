#pragma once
// How much memory the process has used, for the reports and benchmarks (issue 17: peak per stage).

namespace spheremorph::core {

// The process's peak resident memory so far in MB (VmHWM of /proc/self/status), or -1 where the
// system does not say.
double peakResidentMegabytes();

} // namespace spheremorph::core
