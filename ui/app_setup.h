#pragma once
// Process-wide setup shared by the GUI executable and the GUI tests.
#include <QString>

class QApplication;

namespace spheremorph::ui {

// Requests an OpenGL 3.3 core context with depth buffer and 4x multisampling for every widget;
// call before constructing QApplication.
void setDefaultSurfaceFormat();
// Organisation and application names (QSettings location) and version.
void setApplicationIdentity();
// Installs the translation for `language` ("en", "el"), else the one saved in the settings,
// else the system locale's. Returns the language actually installed ("en" when none matched).
QString installTranslations(QApplication& app, const QString& language);

} // namespace spheremorph::ui
