// The hostile-input corpus (tests/support/bad_input_corpus) through the GUI's loader: each file
// either fails with its named error while the previous model stays loaded and drawn, or loads
// with its problem (or the loader's note) shown in the model panel, and the repairable ones are
// repaired by the panel's Repair button. Every error box opens without blocking and closes.
#include "bad_input_corpus.h"
#include "gui_test_support.h"
#include "test_support.h"

#include "ui/main_window.h"
#include "ui/mesh_viewer.h"
#include "ui/model_panel.h"
#include "ui/pipeline_controller.h"

#include <QCheckBox>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <unistd.h>

using namespace spheremorph;

namespace {

// Message boxes the window has open.
QList<QMessageBox*> openBoxes(const QWidget& w) {
  QList<QMessageBox*> out;
  for (QMessageBox* b : w.findChildren<QMessageBox*>())
    if (b->isVisible()) out << b;
  return out;
}

} // namespace

class GuiBadInputTest : public QObject {
  Q_OBJECT
private slots:
  void cleanupTestCase() { spheremorph::test::keepGlDriverForLeakReport(); }
  void everyCaseIsHandledAndThePreviousModelStays() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto cases = test::writeBadInputCorpus(dir.path().toStdString());
    QVERIFY(cases.size() >= 30);
    ui::MainWindow w;  // not quiet: errors open their message box, as for a user
    w.controller()->setAutoRun(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString good = QString::fromStdString(test::samplePath("cactus.off"));
    int failedLoads = 0, loadedWithProblem = 0, repaired = 0, skipped = 0;
    for (const auto& c : cases) {
      if (c.unreadable && geteuid() == 0) {  // root reads anything; the CLI test covers it as `nobody`
        ++skipped;
        continue;
      }
      const QString name = QString::fromStdString(c.name);
      const QString expect = QString::fromStdString(c.expect).toHtmlEscaped();
      w.openModel(0, good);
      QTRY_VERIFY_WITH_TIMEOUT(w.controller()->model(0) && w.controller()->model(0)->path == QFileInfo(good).absoluteFilePath() &&
                                   !w.controller()->isBusy(), 60000);
      const auto before = w.controller()->model(0);
      QSignalSpy failed(w.controller(), &ui::PipelineController::modelFailed);
      QSignalSpy changed(w.controller(), &ui::PipelineController::modelChanged);
      w.openModel(0, QString::fromStdString(c.path));
      QTRY_VERIFY2_WITH_TIMEOUT((failed.count() + changed.count()) == 1 && !w.controller()->isBusy(), qPrintable(name), 60000);
      const QString panel = w.modelPanel(0)->reportText();
      if (failed.count() == 1) {
        ++failedLoads;
        QVERIFY2(c.exitCode == 2, qPrintable(name + QStringLiteral(": the CLI accepts it, the GUI did not: ") + panel));
        QCOMPARE(w.controller()->model(0), before);  // the previous model stays ...
        QVERIFY(w.viewer()->hasLayer(QStringLiteral("model A")));  // ... and stays on screen
        QVERIFY2(panel.contains(expect), qPrintable(name + QStringLiteral(": ") + panel));
        // One warning box, open without blocking the event loop (we are running), and it closes.
        const auto boxes = openBoxes(w);
        QVERIFY2(boxes.size() == 1, qPrintable(name));
        QVERIFY(boxes.front()->text().contains(QString::fromStdString(c.expect)));
        boxes.front()->close();
        QTRY_VERIFY(openBoxes(w).isEmpty());
        continue;
      }
      QVERIFY2(w.controller()->model(0) != before, qPrintable(name));
      QVERIFY2(openBoxes(w).isEmpty(), qPrintable(name));
      const bool repair = std::find(c.extraArgs.begin(), c.extraArgs.end(), "--repair") != c.extraArgs.end();
      if (!repair) {
        // Loaded: the panel names the problem the CLI reports (or the loader's note).
        ++loadedWithProblem;
        QVERIFY2(panel.contains(expect), qPrintable(name + QStringLiteral(": ") + panel));
        QVERIFY2(ui::morphable(w.controller()->model(0)->report) == (c.exitCode == 0), qPrintable(name));
        continue;
      }
      // Repairable: the panel offers Repair, and pressing it gives a morphable model and says what it did.
      ++repaired;
      QPushButton* button = w.modelPanel(0)->repairButton();
      QVERIFY2(button->isVisible() && button->isEnabled(), qPrintable(name));
      const bool largest = std::find(c.extraArgs.begin(), c.extraArgs.end(), "--keep-largest") != c.extraArgs.end();
      if (auto* box = w.modelPanel(0)->findChild<QCheckBox*>(); box && box->isVisible()) box->setChecked(largest);
      QSignalSpy repairedSpy(w.controller(), &ui::PipelineController::modelChanged);
      QTest::mouseClick(button, Qt::LeftButton);
      QTRY_VERIFY_WITH_TIMEOUT(repairedSpy.count() == 1 && !w.controller()->isBusy(), 60000);
      QVERIFY2(ui::morphable(w.controller()->model(0)->report), qPrintable(name));
      QVERIFY2(w.modelPanel(0)->reportText().contains(expect), qPrintable(name + QStringLiteral(": ") + w.modelPanel(0)->reportText()));
    }
    qInfo("%d cases: %d refused with the old model kept, %d loaded with their problem shown, %d repaired, %d skipped (root)",
          static_cast<int>(cases.size()), failedLoads, loadedWithProblem, repaired, skipped);
    QVERIFY(failedLoads >= 15 && loadedWithProblem >= 10 && repaired >= 5);
  }
};

SPHEREMORPH_GUI_TEST_MAIN(GuiBadInputTest)
#include "gui_test_bad_input.moc"
