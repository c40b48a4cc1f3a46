#pragma once
// Progress reporting and cancellation for long pipeline stages, free of any UI toolkit.
#include <atomic>
#include <string_view>

namespace spheremorph::core {

// Receives progress from a long stage and answers whether the user asked to cancel.
// Stages poll cancelled() often (at least every ~50 ms of work) and stop promptly when it is true.
class Progress {
public:
  virtual ~Progress() = default;
  // Reports that `fraction` (0..1) of the stage named `stage` is done.
  virtual void report(double fraction, std::string_view stage) { (void)fraction; (void)stage; }
  // True once the work should stop; the stage then returns a Cancelled status.
  [[nodiscard]] virtual bool cancelled() const { return false; }
};

// A Progress that ignores reports and is cancelled through an atomic flag (CLI, tests).
class FlagProgress : public Progress {
public:
  // Asks the running stage to stop.
  void cancel() { flag_.store(true); }
  [[nodiscard]] bool cancelled() const override { return flag_.load(); }

private:
  std::atomic<bool> flag_{false};
};

// Maps a sub-range [begin, end] of a parent's progress onto a child stage.
class SubProgress : public Progress {
public:
  SubProgress(Progress& parent, double begin, double end) : parent_(parent), begin_(begin), end_(end) {}
  void report(double fraction, std::string_view stage) override {
    parent_.report(begin_ + (end_ - begin_) * fraction, stage);
  }
  [[nodiscard]] bool cancelled() const override { return parent_.cancelled(); }

private:
  Progress& parent_;
  double begin_;
  double end_;
};

// Returns a Progress that never cancels, for callers that do not care.
Progress& nullProgress();

} // namespace spheremorph::core
