// `spheremorph-cli spheremap` end to end: the written mesh lies on the unit sphere, keeps the
// input's vertex order and faces, passes the exact certificate; the JSON report and exit codes.
#include "core/common/json.h"
#include "core/io/load_mesh.h"
#include "core/sphere/certify.h"
#include "support/test_support.h"

#include <QProcess>
#include <QtTest>

#include <fstream>
#include <sstream>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

int runCli(const QStringList& args, QString* err = nullptr) {
  QProcess p;
  p.start(SPHEREMORPH_CLI, args);
  if (!p.waitForFinished(120000)) return -1;
  if (err) *err = QString::fromUtf8(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
}

} // namespace

class TestSphereCli : public QObject {
  Q_OBJECT

private slots:
  void writesACertifiedSphereMeshAndReport() {
    const std::string dir = test::makeTempDir("spheremap-cli");
    for (const char* ext : {".ply", ".obj"}) {
      const std::string out = dir + "/hand" + ext, json = dir + "/hand.json";
      QString err;
      const int code = runCli({"spheremap", QString::fromStdString(test::samplePath("hand.off")), "-o",
                               QString::fromStdString(out), "--json", QString::fromStdString(json)},
                              &err);
      QVERIFY2(code == 0, qPrintable(err));
      const Mesh in = test::loadSample("hand.off");
      const Mesh m = loadMesh(out).mesh;
      QCOMPARE(m.vertexCount(), in.vertexCount());
      QVERIFY(m.F == in.F);
      QVERIFY(((m.V.rowwise().norm().array() - 1.0).abs() < 1e-6).all());
      QVERIFY(certifySphereMap(m.V, m.F).valid());
      std::ifstream f(json);
      std::stringstream text;
      text << f.rdbuf();
      const Json j = Json::parse(text.str());
      QCOMPARE(j.at("faces").get<double>(), static_cast<double>(in.faceCount()));
      QCOMPARE(j.at("flipped").get<double>(), 0.0);
      QCOMPARE(j.at("degenerate").get<double>(), 0.0);
      QVERIFY(j.at("objective").get<double>() > 0);
    }
  }

  void exitCodes() {
    const std::string dir = test::makeTempDir("spheremap-cli-codes");
    QString err;
    QCOMPARE(runCli({"spheremap", QString::fromStdString(test::samplePath("cactus.off"))}, &err), 1);  // no -o
    QCOMPARE(runCli({"spheremap", QString::fromStdString(test::samplePath("cactus.off")), "-o",
                     QString::fromStdString(dir + "/x.ply"), "--solver", "magic"}),
             1);
    QCOMPARE(runCli({"spheremap", QString::fromStdString(test::samplePath("elk.off")), "-o",
                     QString::fromStdString(dir + "/elk.ply")},
                    &err),
             2);  // genus 1
    QVERIFY2(err.contains("genus"), qPrintable(err));
    QCOMPARE(runCli({"spheremap", QString::fromStdString(dir + "/missing.off"), "-o",
                     QString::fromStdString(dir + "/m.ply")}),
             2);
    QCOMPARE(runCli({"spheremap", QString::fromStdString(test::samplePath("cactus.off")), "-o",
                     QString::fromStdString(dir + "/c.ply"), "--init", "thermal", "--solver", "ipopt",
                     "--max-iterations", "300"},
                    &err),
             0);
  }
};

QTEST_GUILESS_MAIN(TestSphereCli)
#include "test_sphere_cli.moc"
