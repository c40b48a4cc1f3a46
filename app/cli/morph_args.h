#pragma once
// The command line of `spheremorph-cli morph`, parsed into the pipeline's inputs.
#include "core/pipeline/pipeline.h"

#include <optional>
#include <string>
#include <vector>

namespace spheremorph::cli {

// What `morph` was asked to do.
struct MorphRequest {
  std::string pathA, pathB;
  core::PipelineOptions options;       // the pipeline's defaults, changed by the flags
  std::string features = "auto";       // as given: auto, none or a pairs file (the report's "features")
  std::string pairsFile;               // --features PAIRS.csv, or ""
  std::vector<std::string> landmarks;  // --landmarks A_FILE B_FILE, or empty
  core::ExportOptions output;
  std::optional<std::string> json;     // --json FILE
  std::string cacheDir;                // --cache DIR, or ""
  bool repair = false;                 // --repair: repair both models (CGAL PMP) before mapping
  bool keepLargest = false;            // --keep-largest: with --repair, keep each model's largest component
};

// Parses morph's arguments. Returns nothing, with the exit code in `exitCode`, after printing the
// help (0) or a usage error (1: malformed, missing or contradictory flags).
std::optional<MorphRequest> parseMorphRequest(const std::vector<std::string>& argv, int& exitCode);

} // namespace spheremorph::cli
