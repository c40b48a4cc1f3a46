#include "ui/app_setup.h"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTranslator>

namespace spheremorph::ui {

void setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  QSurfaceFormat::setDefaultFormat(format);
}

void setApplicationIdentity() {
  QCoreApplication::setOrganizationName(QStringLiteral("Spheremorph"));
  QCoreApplication::setApplicationName(QStringLiteral("spheremorph"));
  QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
}

QString installTranslations(QApplication& app, const QString& language) {
  QString lang = language;
  if (lang.isEmpty()) lang = QSettings().value(QStringLiteral("language")).toString();
  if (lang.isEmpty()) lang = QLocale::system().name().section(QLatin1Char('_'), 0, 0);
  if (lang == QLatin1String("en")) return lang;
  auto* own = new QTranslator(&app);
  if (!own->load(QStringLiteral(":/i18n/spheremorph_") + lang)) {
    delete own;
    return QStringLiteral("en");
  }
  app.installTranslator(own);
  auto* qt = new QTranslator(&app);
  if (qt->load(QStringLiteral("qtbase_") + lang, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    app.installTranslator(qt);
  else
    delete qt;
  return lang;
}

} // namespace spheremorph::ui
