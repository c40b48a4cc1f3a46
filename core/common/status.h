#pragma once
// Outcome of a pipeline stage: a status code and a message a user can act on.
#include <stdexcept>
#include <string>

namespace spheremorph::core {

// How a stage ended. The numeric values are the CLI's exit codes.
enum class Status : int {
  Ok = 0,
  BadInput = 2,   // the input cannot be used (unreadable, not a closed genus-0 surface, ...)
  Failed = 3,     // the computation did not produce a valid result
  Cancelled = 4,  // the user cancelled
};

// Short English name of a status ("ok", "bad input", "failed", "cancelled").
const char* statusName(Status status);

// What to tell a user when an allocation failed while `doing` (e.g. "the sphere map"): the models
// need more memory than the process may use, and what to try.
std::string outOfMemoryMessage(const std::string& doing);

// Thrown for I/O failures and broken preconditions; caught by the CLI and the UI controller.
class Error : public std::runtime_error {
public:
  Error(Status status, const std::string& message) : std::runtime_error(message), status_(status) {}
  // The status this error maps to (BadInput for unreadable files, Failed otherwise).
  [[nodiscard]] Status status() const { return status_; }

private:
  Status status_;
};

} // namespace spheremorph::core
