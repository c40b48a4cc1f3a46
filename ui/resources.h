#pragma once
// The Qt resources of resources/spheremorph.qrc (shaders, application icon) in the static UI library.

namespace spheremorph::ui {

// Registers the resources once (a static library's resources are not registered by themselves);
// every user of :/shaders or :/icons calls it first. Safe to call many times.
void initResources();

} // namespace spheremorph::ui
