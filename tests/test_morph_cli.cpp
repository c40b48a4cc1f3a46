// `spheremorph-cli morph` end to end: exit codes, frames, and the JSON report's correspondence.
#include "core/common/json.h"
#include "core/io/load_mesh.h"
#include "support/test_support.h"

#include <QtTest>

#include <filesystem>

using namespace spheremorph::core;
namespace fs = std::filesystem;

namespace {

QString cliPath() { return QCoreApplication::applicationDirPath() + "/../app/spheremorph-cli"; }

int runCli(const QStringList& args, QString* err = nullptr) {
  QProcess p;
  p.start(cliPath(), args);
  if (!p.waitForFinished(300000)) return -1;
  if (err) *err = QString::fromLocal8Bit(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

} // namespace

class TestMorphCli : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    if (!QFileInfo::exists(cliPath())) QSKIP("spheremorph-cli is not built");
  }

  void morphWritesFramesAndReport() {
    const std::string dir = spheremorph::test::makeTempDir("morph-cli");
    const QString a = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const QString b = QString::fromStdString(spheremorph::test::samplePath("cactus.off"));
    const QString json = QString::fromStdString(dir + "/report.json");
    QString err;
    QCOMPARE(runCli({"morph", a, b, "--frames", "3", "--out", QString::fromStdString(dir + "/frames"), "--json", json}, &err), 0);
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const Json r = Json::parse(f.readAll().toStdString());
    for (const char* key : {"merged_vertices", "merged_faces", "intersections", "timings", "spheremap_a", "spheremap_b",
                            "b_transform", "a_vertex_to_merged", "b_vertex_to_merged"})
      QVERIFY2(r.find(key) != nullptr, key);
    for (const char* key : {"load", "spheremap_a", "spheremap_b", "merge", "export"})
      QVERIFY2(r.at("timings").find(key) != nullptr, key);
    const Mesh A = spheremorph::test::loadSample("hand.off"), B = spheremorph::test::loadSample("cactus.off");
    const auto& aMap = r.at("a_vertex_to_merged").asArray();
    const auto& bMap = r.at("b_vertex_to_merged").asArray();
    QCOMPARE(int(aMap.size()), A.vertexCount());
    QCOMPARE(int(bMap.size()), B.vertexCount());
    LoadOptions lo;
    lo.weldSeams = false;
    const Mesh first = loadMesh(dir + "/frames/frame_0000.obj", lo).mesh;
    const Mesh last = loadMesh(dir + "/frames/frame_0002.obj", lo).mesh;
    QCOMPARE(first.vertexCount(), int(r.at("merged_vertices").asNumber()));
    QCOMPARE(first.faceCount(), int(r.at("merged_faces").asNumber()));
    QVERIFY(first.F == last.F);
    // Frame 0 holds A's vertices at their own positions, the last frame B's.
    const double da = boundingBoxDiagonal(A.V), db = boundingBoxDiagonal(B.V);
    for (int i = 0; i < A.vertexCount(); ++i)
      QVERIFY((first.V.row(int(aMap[i].asNumber())) - A.V.row(i)).norm() <= 1e-12 * da);
    for (int i = 0; i < B.vertexCount(); ++i)
      QVERIFY((last.V.row(int(bMap[i].asNumber())) - B.V.row(i)).norm() <= 1e-12 * db);
  }

  void exitCodes() {
    const QString a = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const QString torus = QString::fromStdString(spheremorph::test::samplePath("elk.off"));
    const QString out = QString::fromStdString(spheremorph::test::makeTempDir("morph-cli-codes"));
    QString err;
    QCOMPARE(runCli({"morph", a, a, "--frames", "1", "--out", out}), 1);
    // A pairs file that is not there is bad input, named in the message.
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--features", out + "/nothere.csv"}, &err), 2);
    QVERIFY(err.contains("nothere.csv"));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--epsilon-deg", "-1"}), 1);
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--format", "stl"}), 1);
    QCOMPARE(runCli({"morph", a, torus, "--frames", "2", "--out", out}, &err), 2);
    QVERIFY(err.contains("genus"));
    QCOMPARE(runCli({"morph", a, a + ".missing", "--frames", "2", "--out", out}), 2);
  }
};

QTEST_GUILESS_MAIN(TestMorphCli)
#include "test_morph_cli.moc"
