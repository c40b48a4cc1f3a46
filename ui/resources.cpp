#include "ui/resources.h"

#include <QtGlobal>

// Q_INIT_RESOURCE declares a function of the global namespace, so it is called from here.
static void registerSpheremorphResources() { Q_INIT_RESOURCE(spheremorph); }

namespace spheremorph::ui {

void initResources() {
  static const bool registered = (registerSpheremorphResources(), true);
  (void)registered;
}

} // namespace spheremorph::ui
