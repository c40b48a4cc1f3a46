#include "core/common/memory.h"

#include <fstream>
#include <string>

namespace spheremorph::core {

double peakResidentMegabytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:  1234 kB"
  return -1;
}

} // namespace spheremorph::core
