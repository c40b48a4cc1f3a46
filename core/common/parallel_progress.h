#pragma once
// One progress shared by stages that run at the same time on different threads.
#include "core/common/progress.h"

#include <mutex>
#include <string_view>
#include <vector>

namespace spheremorph::core {

// Lets `count` stages running at once on different threads share one parent's progress: child(i)
// is stage i's Progress, and the parent is told the mean of the children's fractions (one report
// at a time, so a parent that is not thread-safe, such as a terminal bar, stays whole).
class ParallelProgress {
public:
  ParallelProgress(Progress& parent, int count) : parent_(parent), fractions_(static_cast<std::size_t>(count)) {
    for (Child& c : fractions_) c.owner = this;
  }
  // The Progress of stage `i` (0 <= i < count).
  Progress& child(int i) { return fractions_[static_cast<std::size_t>(i)]; }

private:
  struct Child : Progress {
    ParallelProgress* owner = nullptr;
    double fraction = 0;  // guarded by owner->mutex_
    void report(double f, std::string_view stage) override {
      const std::lock_guard<std::mutex> lock(owner->mutex_);
      fraction = f;
      double sum = 0;
      for (const Child& c : owner->fractions_) sum += c.fraction;
      owner->parent_.report(sum / static_cast<double>(owner->fractions_.size()), stage);
    }
    [[nodiscard]] bool cancelled() const override { return owner->parent_.cancelled(); }
  };
  Progress& parent_;
  std::mutex mutex_;
  std::vector<Child> fractions_;
};

} // namespace spheremorph::core
