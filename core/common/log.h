#pragma once
// Core never prints: it sends log lines to an injected sink.
#include <functional>
#include <string>

namespace spheremorph::core {

// Severity of a log line.
enum class LogLevel { Debug, Info, Warning };

// A destination for log lines; empty means discard.
using LogSink = std::function<void(LogLevel, const std::string&)>;

// Sends `message` to `sink` when it is set.
inline void logTo(const LogSink& sink, LogLevel level, const std::string& message) {
  if (sink) sink(level, message);
}

} // namespace spheremorph::core
