#pragma once
// The CLI's progress: a one-line bar on stderr when it is a terminal, and Ctrl-C as cancel.
#include "core/common/progress.h"

#include <csignal>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace spheremorph::cli {

// Cancellable progress drawing "NN% stage" on stderr (only when stderr is a terminal). While it
// lives, SIGINT cancels the running stage instead of killing the process, so outputs stay whole.
class TerminalProgress : public core::FlagProgress {
public:
  TerminalProgress() : draw_(isatty(STDERR_FILENO) != 0) {
    active() = this;
    previous_ = std::signal(SIGINT, [](int) {
      if (active()) active()->cancel();
    });
  }
  ~TerminalProgress() override {
    std::signal(SIGINT, previous_);
    active() = nullptr;
    clear();
  }
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void report(double fraction, std::string_view stage) override {
    if (!draw_) return;
    const int percent = static_cast<int>(fraction * 100 + 0.5);
    if (percent == last_ && stage == lastStage_) return;
    last_ = percent;
    lastStage_ = std::string(stage);
    std::fprintf(stderr, "\r%3d%% %-50.50s", percent, lastStage_.c_str());
    std::fflush(stderr);
  }

  // Erases the bar (before printing results); the next report draws it again.
  void clear() {
    if (draw_ && last_ >= 0) std::fprintf(stderr, "\r%60s\r", "");
    last_ = -1;
  }

private:
  static TerminalProgress*& active() {
    static TerminalProgress* instance = nullptr;
    return instance;
  }
  bool draw_;
  int last_ = -1;
  std::string lastStage_;
  void (*previous_)(int) = SIG_DFL;
};

} // namespace spheremorph::cli
