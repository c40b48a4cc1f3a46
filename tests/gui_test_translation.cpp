// The Greek translation is complete and used: every translatable string lupdate finds in ui/
// has a Greek translation keeping its placeholders, and the window speaks Greek with it.
#include "gui_test_support.h"

#include "ui/app_setup.h"
#include "ui/main_window.h"

#include <QMenuBar>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <map>

using namespace spheremorph;

namespace {

// "context|source text" -> translation forms (one, or several for %n plurals), from a .ts file.
// The context is part of the key: a string found under another class name is not translated.
std::map<QString, QStringList> readTs(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  std::map<QString, QStringList> out;
  QXmlStreamReader xml(&file);
  QString context, source;
  QStringList forms;
  bool unfinished = false;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement() && xml.name() == QLatin1String("name")) context = xml.readElementText();
    if (xml.isStartElement() && xml.name() == QLatin1String("source")) source = context + QLatin1Char('|') + xml.readElementText();
    if (xml.isStartElement() && xml.name() == QLatin1String("translation")) {
      unfinished = xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished");
      forms.clear();
      QString text;
      while (!(xml.isEndElement() && xml.name() == QLatin1String("translation")) && !xml.atEnd()) {
        xml.readNext();
        if (xml.isCharacters()) text += xml.text();
        if (xml.isEndElement() && xml.name() == QLatin1String("numerusform")) {
          forms << text;
          text.clear();
        }
      }
      if (forms.isEmpty()) forms << text;
      if (unfinished) forms.clear();
      out[source] = forms;
    }
  }
  return out;
}

QStringList placeholders(const QString& text) {
  QStringList out;
  auto it = QRegularExpression(QStringLiteral("%[0-9n]")).globalMatch(text);
  while (it.hasNext()) out << it.next().captured();
  out.sort();
  out.removeDuplicates();
  return out;
}

} // namespace

class GuiTranslationTest : public QObject {
  Q_OBJECT
private slots:
  void greekCoversEverySourceString() {
    const QString root = QStringLiteral(SPHEREMORPH_SOURCE_DIR);
    const auto greek = readTs(root + QStringLiteral("/translations/spheremorph_el.ts"));
    QVERIFY(greek.size() > 100);
    // What the sources hold today, extracted by lupdate into a scratch file.
    QTemporaryDir dir;
    const QString scratch = dir.filePath(QStringLiteral("now.ts"));
    QString lupdate = QLibraryInfo::path(QLibraryInfo::BinariesPath) + QStringLiteral("/lupdate");
    if (!QFileInfo::exists(lupdate)) lupdate = QStringLiteral("/usr/lib/qt6/bin/lupdate");
    QProcess run;
    run.start(lupdate, {QStringLiteral("-silent"), QStringLiteral("-I"), root, QStringLiteral("-locations"), QStringLiteral("none"), root + QStringLiteral("/ui"),
                        root + QStringLiteral("/app"), QStringLiteral("-ts"), scratch});
    QVERIFY2(run.waitForFinished(120000) && run.exitCode() == 0, qPrintable(QString::fromUtf8(run.readAllStandardError())));
    const auto now = readTs(scratch);
    QVERIFY(now.size() >= greek.size() - 5);
    QStringList missing, broken;
    for (const auto& [source, unused] : now) {
      auto it = greek.find(source);
      if (it == greek.end() || it->second.isEmpty() || it->second.contains(QString())) {
        missing << source;
        continue;
      }
      for (const QString& form : it->second)
        if (placeholders(form) != placeholders(source) && !(source.contains(QStringLiteral("%n")) && placeholders(form).isEmpty()))
          broken << source;
    }
    QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("untranslated: ") + missing.join(QStringLiteral(" | "))));
    QVERIFY2(broken.isEmpty(), qPrintable(QStringLiteral("placeholders differ: ") + broken.join(QStringLiteral(" | "))));
  }

  void windowSpeaksGreek() {
    auto* app = qobject_cast<QApplication*>(QCoreApplication::instance());
    QCOMPARE(ui::installTranslations(*app, QStringLiteral("el")), QStringLiteral("el"));
    ui::MainWindow w;
    QStringList menus;
    for (QAction* a : w.menuBar()->actions()) menus << a->text();
    QVERIFY2(menus.contains(QStringLiteral("&Αρχείο")) && menus.contains(QStringLiteral("&Επεξεργασία")), qPrintable(menus.join(QLatin1Char(','))));
    QCOMPARE(w.windowTitle(), QStringLiteral("Spheremorph"));
    // resources/spheremorph.qrc: the application icon (256 x 256) and the shaders are compiled in.
    QCOMPARE(w.windowIcon().actualSize(QSize(256, 256)), QSize(256, 256));
    for (const char* shader : {":/shaders/morph.vert", ":/shaders/surface.frag", ":/shaders/lines.geom"})
      QVERIFY2(QFile::exists(QString::fromLatin1(shader)), shader);
    // An unknown language falls back to English.
    QCOMPARE(ui::installTranslations(*app, QStringLiteral("xx")), QStringLiteral("en"));
  }
};

SPHEREMORPH_GUI_TEST_MAIN(GuiTranslationTest)
#include "gui_test_translation.moc"
