#include "ui/command_line.h"

#include "ui/views.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QRegularExpression>

namespace spheremorph::ui {

bool parseGuiOptions(const QStringList& arguments, GuiOptions& options, QString& error, QString& helpText) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate("CommandLine", "Spheremorph: feature-based morphing of two genus-0 meshes."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const QCommandLineOption shot(QStringLiteral("screenshot"),
                                QCoreApplication::translate("CommandLine", "Render the view to a PNG file and exit (%v in FILE: the view's name)."),
                                QStringLiteral("FILE"));
  const QCommandLineOption view(QStringLiteral("view"),
                                QCoreApplication::translate("CommandLine", "View to show: %1 (several, comma-separated, with --screenshot FILE containing %v).")
                                    .arg(viewKeys().join(QStringLiteral(", "))),
                                QStringLiteral("NAME"));
  const QCommandLineOption t(QStringLiteral("t"), QCoreApplication::translate("CommandLine", "Morph parameter in [0, 1] for the morph view."),
                             QStringLiteral("T"), QStringLiteral("0.5"));
  const QCommandLineOption size(QStringLiteral("size"), QCoreApplication::translate("CommandLine", "Screenshot size in pixels."),
                                QStringLiteral("WxH"), QStringLiteral("1024x768"));
  const QCommandLineOption lang(QStringLiteral("language"), QCoreApplication::translate("CommandLine", "User interface language (en, el)."),
                                QStringLiteral("CODE"));
  parser.addOptions({shot, view, t, size, lang});
  parser.addPositionalArgument(QStringLiteral("A"), QCoreApplication::translate("CommandLine", "Model A (source)."), QStringLiteral("[A"));
  parser.addPositionalArgument(QStringLiteral("B"), QCoreApplication::translate("CommandLine", "Model B (target)."), QStringLiteral("[B]]"));
  if (!parser.parse(arguments)) {
    error = parser.errorText();
    return false;
  }
  if (parser.isSet(help)) {
    helpText = parser.helpText();
    return false;
  }
  if (parser.isSet(version)) {
    helpText = QCoreApplication::applicationName() + QLatin1Char(' ') + QCoreApplication::applicationVersion();
    return false;
  }
  options.models = parser.positionalArguments();
  if (options.models.size() > 2) {
    error = QCoreApplication::translate("CommandLine", "at most two models (A and B) can be given, not %1").arg(options.models.size());
    return false;
  }
  options.screenshot = parser.value(shot);
  options.views = parser.value(view).split(QLatin1Char(','), Qt::SkipEmptyParts);
  for (const QString& key : options.views)
    if (!viewFromKey(key)) {
      error = QCoreApplication::translate("CommandLine", "unknown view '%1'; choose one of %2").arg(key, viewKeys().join(QStringLiteral(", ")));
      return false;
    }
  if (options.views.size() > 1 && !options.screenshot.contains(QStringLiteral("%v"))) {
    error = QCoreApplication::translate("CommandLine", "several views need --screenshot FILE with %v in it (e.g. shots/%v.png)");
    return false;
  }
  bool ok = false;
  options.t = parser.value(t).toDouble(&ok);
  if (!ok || options.t < 0.0 || options.t > 1.0) {
    error = QCoreApplication::translate("CommandLine", "--t needs a number in [0, 1], not '%1'").arg(parser.value(t));
    return false;
  }
  const auto m = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(parser.value(size));
  if (!m.hasMatch() || m.captured(1).toInt() < 16 || m.captured(2).toInt() < 16 || m.captured(1).toInt() > 8192 || m.captured(2).toInt() > 8192) {
    error = QCoreApplication::translate("CommandLine", "--size needs WIDTHxHEIGHT between 16 and 8192, not '%1'").arg(parser.value(size));
    return false;
  }
  options.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
  options.language = parser.value(lang);
  if (!options.screenshot.isEmpty() && options.models.isEmpty()) {
    error = QCoreApplication::translate("CommandLine", "--screenshot needs at least one model");
    return false;
  }
  return true;
}

} // namespace spheremorph::ui
