#pragma once
// The GUI's command line: `spheremorph [--screenshot FILE [--view NAME] [--t T] [--size WxH]] [A [B]]`.
#include <QSize>
#include <QString>
#include <QStringList>

namespace spheremorph::ui {

// What the command line asked for.
struct GuiOptions {
  QStringList models;        // up to two mesh files: A, then B
  QString screenshot;        // render to this PNG and exit; "%v" in it stands for the view key
  QStringList views;         // view keys (see viewKeys()); empty: the default view. Several
                             // (--view a,b,...) need "%v" in the screenshot path: one pipeline run, one PNG each
  double t = 0.5;            // morph parameter for the morph view
  QSize size{1024, 768};     // viewer size for screenshots
  QString language;          // "en", "el" or "" (system / settings)
};

// Parses `arguments` (including the program name). Returns false with a message in `error`;
// sets `helpText` and returns false with an empty error when --help or --version was given.
bool parseGuiOptions(const QStringList& arguments, GuiOptions& options, QString& error, QString& helpText);

} // namespace spheremorph::ui
