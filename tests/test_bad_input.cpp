// The hostile-input corpus through the command-line tool: every case ends with its named error
// and exit code 2, or is accepted after the repair it announces. Nothing crashes or hangs.
#include "bad_input_corpus.h"
#include "test_support.h"

#include <QProcess>
#include <QtTest>

#include <unistd.h>

using namespace spheremorph;

class TestBadInput : public QObject {
  Q_OBJECT
private slots:
  void corpusHasEveryKind() {
    const auto cases = test::writeBadInputCorpus(test::makeTempDir("corpus-count"));
    QVERIFY(cases.size() >= 30);
  }
  void eachCaseHasItsExactOutcome_data() {
    QTest::addColumn<int>("index");
    static const auto cases = test::writeBadInputCorpus(test::makeTempDir("corpus"));
    corpus_ = &cases;
    for (std::size_t i = 0; i < cases.size(); ++i) QTest::newRow(cases[i].name.c_str()) << static_cast<int>(i);
  }
  void eachCaseHasItsExactOutcome() {
    QFETCH(int, index);
    const test::BadInputCase& c = (*corpus_)[static_cast<std::size_t>(index)];
    QStringList args{"info", QString::fromStdString(c.path)};
    for (const auto& a : c.extraArgs) args << QString::fromStdString(a);
    QString program = SPHEREMORPH_CLI;
    if (c.unreadable && ::geteuid() == 0) {
      // root reads anything: read the file as an ordinary user instead.
      if (QStandardPaths::findExecutable("runuser").isEmpty()) QSKIP("runuser is not available to drop root");
      // That user may not reach the build tree (a checkout inside a private folder, such as one
      // made by mktemp -d): it then runs a copy of the CLI placed next to the corpus.
      if (QProcess::execute("runuser", {"-u", "nobody", "--", "test", "-x", program}) != 0) {
        const QString copy = QFileInfo(QString::fromStdString(c.path)).absolutePath() + "/spheremorph-cli";
        QVERIFY(QFile::exists(copy) || QFile::copy(program, copy));
        QVERIFY(QFile::setPermissions(copy, QFile::permissions(copy) | QFileDevice::ExeOther | QFileDevice::ReadOther));
        program = copy;
      }
      args.prepend(program);
      args = QStringList{"-u", "nobody", "--"} + args;
      program = "runuser";
    }
    QProcess p;
    p.start(program, args);
    QVERIFY2(p.waitForFinished(60000), "the CLI hung");
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);  // no crash
    QVERIFY2(p.exitCode() == c.exitCode,
             qPrintable(QString("exit %1, expected %2\n%3%4").arg(p.exitCode()).arg(c.exitCode).arg(out, err)));
    const QString where = c.exitCode == 0 ? out : err;
    QVERIFY2(where.contains(QString::fromStdString(c.expect)),
             qPrintable(QString("expected '%1' in:\n%2").arg(QString::fromStdString(c.expect), where)));
    if (c.exitCode == 0) QVERIFY(out.contains("ready to morph"));
    // Error messages name the file first.
    if (c.exitCode != 0) {
      const QString file = QFileInfo(QString::fromStdString(c.path)).fileName();
      QVERIFY2(err.startsWith(file + ":"), qPrintable(err));
    }
  }

private:
  static inline const std::vector<test::BadInputCase>* corpus_ = nullptr;
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "test_bad_input.moc"
