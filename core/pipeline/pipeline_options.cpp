#include "core/pipeline/pipeline_options.h"

namespace spheremorph::core {

const char* pathMethodName(PathMethod method) { return method == PathMethod::Rigid ? "rigid" : "linear"; }

bool parsePathMethod(const std::string& text, PathMethod& method) {
  if (text == "rigid") method = PathMethod::Rigid;
  else if (text == "linear") method = PathMethod::Linear;
  else return false;
  return true;
}

const char* interSurfaceMethodName(InterSurfaceMethod method) {
  return method == InterSurfaceMethod::Thesis ? "thesis" : "low-distortion";
}

bool parseInterSurfaceMethod(const std::string& name, InterSurfaceMethod& out) {
  for (auto m : {InterSurfaceMethod::LowDistortion, InterSurfaceMethod::Thesis})
    if (name == interSurfaceMethodName(m)) {
      out = m;
      return true;
    }
  return false;
}

const char* overlayName(bool relaxed) { return relaxed ? "relaxed" : "exact"; }

bool parseOverlay(const std::string& text, bool& relaxed) {
  if (text != "relaxed" && text != "exact") return false;
  relaxed = text == "relaxed";
  return true;
}

const char* sameMeshName(bool byIndex) { return byIndex ? "index" : "map"; }

bool parseSameMesh(const std::string& text, bool& byIndex) {
  if (text != "index" && text != "map") return false;
  byIndex = text == "index";
  return true;
}

} // namespace spheremorph::core
