#include "core/pipeline/pipeline_store.h"

#include <algorithm>

namespace spheremorph::core {

const char* stageName(StageId stage) {
  switch (stage) {
  case StageId::Load: return "load";
  case StageId::Validate: return "validate";
  case StageId::Analysis: return "analysis";
  case StageId::Correspondence: return "correspondence";
  case StageId::SphereMap: return "sphere map";
  case StageId::InterSurfaceMap: return "inter-surface map";
  case StageId::Merge: return "merge";
  case StageId::MorphPath: return "morph path";
  case StageId::Export: return "export";
  }
  return "?";
}

bool PipelineStore::has(StageId stage, StageKey key) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(stage);
  if (it == entries_.end()) return false;
  return std::any_of(it->second.begin(), it->second.end(), [&](const Entry& e) { return e.key == key; });
}

void PipelineStore::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

std::shared_ptr<const void> PipelineStore::findAny(StageId stage, StageKey key, std::type_index type) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(stage);
  if (it == entries_.end()) return nullptr;
  for (const Entry& e : it->second)
    if (e.key == key && e.type == type) return e.value;
  return nullptr;
}

void PipelineStore::putAny(StageId stage, StageKey key, std::type_index type, std::shared_ptr<const void> value) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::deque<Entry>& list = entries_[stage];
  list.erase(std::remove_if(list.begin(), list.end(), [&](const Entry& e) { return e.key == key; }), list.end());
  list.push_back(Entry{key, type, std::move(value)});
  while (static_cast<int>(list.size()) > std::max(1, keepPerStage_)) list.pop_front();
}

} // namespace spheremorph::core
