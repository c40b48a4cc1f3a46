#pragma once
// The results the pipeline has computed, each held as shared_ptr<const T> under its stage and key.
#include "core/pipeline/stage.h"

#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>

namespace spheremorph::core {

// Stage results by (stage, key), shared by every Pipeline built on it (the GUI keeps one for its
// whole session, the CLI one per run). Thread-safe. The sphere maps also persist in a folder (the
// sphere cache, core/sphere/sphere_cache.h) when one is set, so they survive the process.
class PipelineStore {
public:
  // `persistentDir`: the sphere cache's folder ("" for none); `keepPerStage`: results kept per
  // stage before the oldest is dropped (two models, a current and a previous input each).
  explicit PipelineStore(std::string persistentDir = {}, int keepPerStage = 4)
      : persistentDir_(std::move(persistentDir)), keepPerStage_(keepPerStage) {}

  // The result of `stage` stored under `key`, or nullptr.
  template <class T>
  [[nodiscard]] std::shared_ptr<const T> find(StageId stage, StageKey key) const {
    return std::static_pointer_cast<const T>(findAny(stage, key, typeid(T)));
  }
  // Stores `result` of `stage` under `key` (replacing one with the same key).
  template <class T>
  void put(StageId stage, StageKey key, std::shared_ptr<const T> result) {
    putAny(stage, key, typeid(T), std::move(result));
  }
  // True when a result of `stage` is stored under `key`.
  [[nodiscard]] bool has(StageId stage, StageKey key) const;
  // Drops every result (memory); the persistent folder stays.
  void clear();
  // The sphere cache's folder, or "".
  [[nodiscard]] const std::string& persistentDir() const { return persistentDir_; }

private:
  struct Entry {
    StageKey key;
    std::type_index type;
    std::shared_ptr<const void> value;
  };
  std::shared_ptr<const void> findAny(StageId stage, StageKey key, std::type_index type) const;
  void putAny(StageId stage, StageKey key, std::type_index type, std::shared_ptr<const void> value);

  mutable std::mutex mutex_;
  std::map<StageId, std::deque<Entry>> entries_;  // newest last
  std::string persistentDir_;
  int keepPerStage_;
};

} // namespace spheremorph::core
