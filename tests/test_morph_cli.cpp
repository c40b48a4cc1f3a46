// `spheremorph-cli morph` end to end: exit codes, frames, and the JSON report's correspondence.
#include "core/common/json.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/mesh/primitives.h"
#include "core/mesh/surface_distance.h"
#include "support/test_support.h"

#include <QtTest>

#include <csignal>
#include <filesystem>
#include <functional>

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

// Starts the CLI with `args`, sends it SIGINT (Ctrl-C) once `ready()` is true (polled every 5 ms),
// and returns its exit code (-1 when it crashed or did not end in time); `latency` receives the
// seconds from the signal to the process's end.
int interruptCli(const QStringList& args, const std::function<bool()>& ready, double& latency) {
  QProcess p;
  p.start(cliPath(), args);
  if (!p.waitForStarted()) return -1;
  QElapsedTimer clock;
  clock.start();
  while (!ready() && clock.elapsed() < 120000 && p.state() == QProcess::Running) p.waitForFinished(5);
  if (p.state() != QProcess::Running) return -1;  // it finished before it could be interrupted
  QElapsedTimer sinceSignal;
  sinceSignal.start();
  ::kill(static_cast<pid_t>(p.processId()), SIGINT);
  if (!p.waitForFinished(60000)) return -1;
  latency = static_cast<double>(sinceSignal.nsecsElapsed()) * 1e-9;
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

// The "status" written in a CLI JSON report.
std::string reportStatus(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return "no report";
  return Json::parse(f.readAll().toStdString()).at("status").get<std::string>();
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
    // The plain overlay (features off): B ends as loaded, not aligned to A.
    QCOMPARE(runCli({"morph", a, b, "--frames", "3", "--out", QString::fromStdString(dir + "/frames"), "--features", "none",
                     "--json", json}, &err), 0);
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const Json r = Json::parse(f.readAll().toStdString());
    for (const char* key : {"merged_vertices", "merged_faces", "intersections", "timings", "spheremap_a", "spheremap_b",
                            "b_transform", "a_vertex_to_merged", "b_vertex_to_merged"})
      QVERIFY2(r.contains(key), key);
    for (const char* key : {"load", "spheremap_a", "spheremap_b", "merge", "export"})
      QVERIFY2(r.at("timings").contains(key), key);
    // The process's peak memory after each stage: positive, never falling.
    double previous = 0;
    for (const char* key : {"load", "validate", "sphere map", "inter-surface map", "merge", "export"}) {
      QVERIFY2(r.at("peak_memory_mb").contains(key), key);
      const double mb = r.at("peak_memory_mb").at(key).get<double>();
      QVERIFY(mb > 0 && mb >= previous);
      previous = mb;
    }
    const Mesh A = spheremorph::test::loadSample("hand.off"), B = spheremorph::test::loadSample("cactus.off");
    const Json& aMap = r.at("a_vertex_to_merged");
    const Json& bMap = r.at("b_vertex_to_merged");
    QCOMPARE(int(aMap.size()), A.vertexCount());
    QCOMPARE(int(bMap.size()), B.vertexCount());
    LoadOptions lo;
    lo.weldSeams = false;
    const Mesh first = loadMesh(dir + "/frames/frame_0000.obj", lo).mesh;
    const Mesh last = loadMesh(dir + "/frames/frame_0002.obj", lo).mesh;
    QCOMPARE(first.vertexCount(), r.at("merged_vertices").get<int>());
    QCOMPARE(first.faceCount(), r.at("merged_faces").get<int>());
    QVERIFY(first.F == last.F);
    // Frame 0 holds A's vertices at their own positions, the last frame B's.
    const double da = boundingBoxDiagonal(A.V), db = boundingBoxDiagonal(B.V);
    for (int i = 0; i < A.vertexCount(); ++i)
      QVERIFY((first.V.row(aMap.at(i).get<int>()) - A.V.row(i)).norm() <= 1e-12 * da);
    for (int i = 0; i < B.vertexCount(); ++i)
      QVERIFY((last.V.row(bMap.at(i).get<int>()) - B.V.row(i)).norm() <= 1e-12 * db);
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
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--same-mesh", "maybe"}, &err), 1);
    QVERIFY2(err.contains("--same-mesh"), qPrintable(err));
  }

  // A model morphed into itself pairs its vertices by index (the report says "by-index" and the
  // merged mesh is the model); --same-mesh map maps it like any two models.
  void sameMeshIsPairedByIndex() {
    const QString a = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const std::string dir = spheremorph::test::makeTempDir("morph-cli-same");
    const QString json = QString::fromStdString(dir + "/report.json");
    const auto report = [&] {
      QFile f(json);
      return f.open(QIODevice::ReadOnly) ? Json::parse(f.readAll().toStdString()) : Json();
    };
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", QString::fromStdString(dir + "/frames"), "--json", json}), 0);
    const int faces = spheremorph::test::loadSample("hand.off").faceCount();
    QCOMPARE(report().at("map").get<std::string>(), std::string("by-index"));
    QCOMPARE(report().at("merged_faces").get<int>(), faces);
    // One sphere map (A's) and no features stage: the report has neither B's map nor the features.
    QVERIFY(report().contains("spheremap_a") && !report().contains("spheremap_b"));
    QVERIFY(!report().contains("features_report"));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", QString::fromStdString(dir + "/frames"), "--json", json,
                     "--same-mesh", "map"}), 0);
    QCOMPARE(report().at("map").get<std::string>(), std::string("low-distortion"));
    QVERIFY(report().at("merged_faces").get<int>() > faces);
    QVERIFY(report().contains("spheremap_b") && report().contains("features_report"));
  }

  // Contradictory or repeated flags are usage errors (exit 1) that say what is wrong.
  void contradictoryFlags() {
    const QString a = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const QString out = QString::fromStdString(spheremorph::test::makeTempDir("morph-cli-flags"));
    QString err;
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--features", "none", "--epsilon-deg", "5"}, &err), 1);
    QVERIFY2(err.contains("--epsilon-deg tunes the feature map, which --features none without --landmarks does not run"),
             qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--features", "none", "--feature-solver", "ipopt"}, &err), 1);
    QVERIFY2(err.contains("--feature-solver tunes the feature map"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--features", "auto", "--features", "none"}, &err), 1);
    QVERIFY2(err.contains("--features given more than once"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--landmarks", "x", "y", "--landmarks", "x", "y"}, &err), 1);
    QVERIFY2(err.contains("--landmarks given twice"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--landmarks", "x"}, &err), 1);
    QVERIFY2(err.contains("--landmarks needs two files"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--keep-largest"}, &err), 1);
    QVERIFY2(err.contains("--keep-largest needs --repair"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--epsilon-deg", "5"}, &err), 1);
    QVERIFY2(err.contains("add --map thesis"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--map", "best"}, &err), 1);
    QVERIFY2(err.contains("unknown --map 'best'"), qPrintable(err));
    QCOMPARE(runCli({"morph", a, a, "--frames", "2", "--out", out, "--overlay", "smooth"}, &err), 1);
    QVERIFY2(err.contains("unknown --overlay 'smooth' (relaxed or exact)"), qPrintable(err));
  }

  // Issue 17 item 2: --max-error E writes a compact merged mesh whose first frame stays within E
  // of A and whose last frame within E of B, both ways; A's and B's vertices keep their places.
  void compactMergedMesh() {
    const std::string dir = spheremorph::test::makeTempDir("morph-cli-compact");
    const QString a = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const QString b = QString::fromStdString(spheremorph::test::samplePath("cactus.off"));
    const QString json = QString::fromStdString(dir + "/report.json"), out = QString::fromStdString(dir + "/frames");
    QString err;
    QCOMPARE(runCli({"morph", a, b, "--frames", "3", "--out", out, "--features", "none", "--max-error", "0.002", "--json", json}, &err), 0);
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const Json r = Json::parse(f.readAll().toStdString());
    const Json& c = r.at("compaction");
    QVERIFY(c.at("compacted").get<bool>());
    QCOMPARE(c.at("faces_after").get<double>(), r.at("merged_faces").get<double>());
    QVERIFY(c.at("faces_after").get<double>() < 0.5 * c.at("faces_before").get<double>());
    LoadOptions lo;
    lo.weldSeams = false;
    const Mesh first = loadMesh(dir + "/frames/frame_0000.obj", lo).mesh, last = loadMesh(dir + "/frames/frame_0002.obj", lo).mesh;
    const Mesh A = spheremorph::test::loadSample("hand.off"), B = spheremorph::test::loadSample("cactus.off");
    QCOMPARE(first.faceCount(), c.at("faces_after").get<int>());
    const TwoSidedDistance da = twoSidedDistance(first.V, first.F, A.V, A.F, boundingBoxDiagonal(A.V));
    const TwoSidedDistance db = twoSidedDistance(last.V, last.F, B.V, B.F, boundingBoxDiagonal(B.V));
    QVERIFY2(da.max() <= 0.002 && db.max() <= 0.002, qPrintable(QString("%1 %2").arg(da.max()).arg(db.max())));
    QVERIFY(da.max() > 0 && db.max() > 0);
    const Json& aMap = r.at("a_vertex_to_merged");
    for (int i = 0; i < A.vertexCount(); ++i) QVERIFY((first.V.row(aMap.at(i).get<int>()) - A.V.row(i)).norm() <= 1e-12);
    // The bound must be a fraction below 0.1.
    QCOMPARE(runCli({"morph", a, b, "--frames", "2", "--out", out, "--max-error", "-1"}, &err), 1);
    QVERIFY2(err.contains("--max-error must be in [0, 0.1)"), qPrintable(err));
  }

  // Issue 13: the relaxed overlay (the default) reports its moves, keeps both ends exactly (frame
  // 0 is A and the last frame B at every model vertex) and lowers the map distortion against the
  // same run with --overlay exact.
  void relaxedOverlay() {
    const std::string dir = spheremorph::test::makeTempDir("morph-cli-relax");
    const QString a = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const QString b = QString::fromStdString(spheremorph::test::samplePath("cactus.off"));
    auto run = [&](bool relax) {
      const QString json = QString::fromStdString(dir + (relax ? "/relaxed.json" : "/plain.json"));
      const QString out = QString::fromStdString(dir + (relax ? "/relaxed" : "/plain"));
      QStringList args{"morph", a, b, "--frames", "2", "--out", out, "--features", "none", "--json", json};
      if (!relax) args << "--overlay" << "exact";
      if (runCli(args) != 0) return Json();
      QFile f(json);
      return f.open(QIODevice::ReadOnly) ? Json::parse(f.readAll().toStdString()) : Json();
    };
    const Json plain = run(false), relaxed = run(true);
    QVERIFY(plain.is_object() && relaxed.is_object());
    QVERIFY(!plain.contains("overlay_relaxation"));
    QVERIFY(relaxed.at("overlay_relaxation").at("moves").get<int>() > 0);
    QCOMPARE(relaxed.at("merged_faces").get<int>(), plain.at("merged_faces").get<int>());
    const double before = plain.at("map_distortion").at("mean").get<double>(), after = relaxed.at("map_distortion").at("mean").get<double>();
    qInfo("map distortion %.3f -> %.3f", before, after);
    QVERIFY(after < before);
    LoadOptions lo;
    lo.weldSeams = false;
    const Mesh first = loadMesh(dir + "/relaxed/frame_0000.obj", lo).mesh, last = loadMesh(dir + "/relaxed/frame_0001.obj", lo).mesh;
    const Mesh A = spheremorph::test::loadSample("hand.off"), B = spheremorph::test::loadSample("cactus.off");
    const Json &aMap = relaxed.at("a_vertex_to_merged"), &bMap = relaxed.at("b_vertex_to_merged");
    for (int i = 0; i < A.vertexCount(); ++i) QVERIFY((first.V.row(aMap.at(i).get<int>()) - A.V.row(i)).norm() <= 1e-12);
    for (int i = 0; i < B.vertexCount(); ++i) QVERIFY((last.V.row(bMap.at(i).get<int>()) - B.V.row(i)).norm() <= 1e-12);
  }

  // Issue 17: a model too large for the memory the process may use (ulimit -v in a child shell)
  // gets a clear error, exit code 3 and a report, not a crash or a hang.
  void outOfMemoryIsAClearError() {
    if (spheremorph::test::kAddressSanitizer) QSKIP("ASan reserves far more address space than any ulimit -v here");
    const std::string dir = spheremorph::test::makeTempDir("morph-cli-memory");
    const QString big = QString::fromStdString(dir + "/ball.off"), json = QString::fromStdString(dir + "/report.json");
    saveMesh(makeIcosphere(6), big.toStdString());  // 81,920 faces: a merged mesh of ~0.6 GB
    QProcess p;
    p.start("/bin/sh", {"-c", "ulimit -v 300000 && exec \"$0\" morph \"$1\" \"$1\" --frames 2 --features none --out \"$2\" --json \"$3\"",
                        cliPath(), big, QString::fromStdString(dir + "/frames"), json});
    QVERIFY(p.waitForFinished(120000));
    const QString err = QString::fromLocal8Bit(p.readAllStandardError());
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 3);
    QVERIFY2(err.contains("out of memory") && err.contains("simplify them"), qPrintable(err));
    QCOMPARE(reportStatus(json), std::string("failed"));
  }

  // Issue 15 item 2: morph --repair repairs both models first (an open cube gets its hole filled)
  // and lists the changes per model in the report; without it the open model is refused with the hint.
  void repairBeforeMorphing() {
    const QString open = QString::fromStdString(spheremorph::test::samplePath("cube-ouvert.off"));
    const QString hand = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const std::string dir = spheremorph::test::makeTempDir("morph-cli-repair");
    const QString json = QString::fromStdString(dir + "/report.json");
    QString err;
    QCOMPARE(runCli({"morph", open, hand, "--frames", "2", "--out", QString::fromStdString(dir + "/frames")}, &err), 2);
    QVERIFY2(err.contains("open") && err.contains("try --repair"), qPrintable(err));
    // A closed surface with handles (CGAL's 3torus, genus 3): repair cannot help, and the hint says so.
    const QString torus = QString::fromStdString(spheremorph::test::samplePath("3torus.off"));
    QCOMPARE(runCli({"morph", hand, torus, "--frames", "2", "--out", QString::fromStdString(dir + "/frames")}, &err), 2);
    QVERIFY2(err.contains("genus 3") && err.contains("cannot remove handles") && !err.contains("--repair"), qPrintable(err));
    // Both models invalid: each is named with its own problem and its own hint (the open cube's
    // line used to end with the torus's advice).
    QCOMPARE(runCli({"morph", open, torus, "--frames", "2", "--out", QString::fromStdString(dir + "/frames")}, &err), 2);
    const QStringList lines = err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    const auto line = [&](const char* model) {
      for (const QString& l : lines)
        if (l.startsWith(QLatin1String(model))) return l;
      return QString();
    };
    QVERIFY2(line("cube-ouvert.off").contains("open") && line("cube-ouvert.off").contains("try --repair") &&
                 !line("cube-ouvert.off").contains("handles"), qPrintable(err));
    QVERIFY2(line("3torus.off").contains("genus 3") && line("3torus.off").contains("cannot remove handles"), qPrintable(err));
    // Two separate surfaces: after --repair the hint names the flag that keeps the largest.
    const QString two = QString::fromStdString(dir + "/two.off");
    {
      QFile f(two);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n"
              "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n3 4 6 5\n3 4 5 7\n3 5 6 7\n3 6 4 7\n");
    }
    QCOMPARE(runCli({"morph", two, hand, "--frames", "2", "--repair", "--out", QString::fromStdString(dir + "/frames")}, &err), 2);
    QVERIFY2(err.contains("2 separate components") && err.contains("--keep-largest"), qPrintable(err));
    QCOMPARE(runCli({"morph", open, hand, "--frames", "2", "--out", QString::fromStdString(dir + "/frames"), "--repair",
                     "--features", "none", "--json", json}, &err), 0);
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const Json r = Json::parse(f.readAll().toStdString());
    const Json& forA = r.at("repairs").at("a");
    QVERIFY(!forA.empty());
    bool filled = false;
    for (const Json& change : forA) filled = filled || change.get<std::string>().find("filled 1 hole") != std::string::npos;
    QVERIFY(filled);
    QVERIFY(r.at("repairs").at("b").empty());  // the hand needed nothing
    QCOMPARE(r.at("status").get<std::string>(), std::string("ok"));
  }

  // Ctrl-C cancels the running stage instead of killing the process: exit code 4 within 0.5 s, a
  // report that says so, and only whole files in the output folder.
  void ctrlCCancels() {
    const std::string dir = spheremorph::test::makeTempDir("morph-cli-sigint");
    const QString json = QString::fromStdString(dir + "/report.json");
    double latency = 0;

    // While the sphere maps are computed (man.off alone takes seconds): nothing is written.
    const QString man = QString::fromStdString(spheremorph::test::samplePath("man.off"));
    const QString bunny = QString::fromStdString(spheremorph::test::samplePath("bunny00.off"));
    const QString early = QString::fromStdString(dir + "/early");
    QElapsedTimer started;
    started.start();
    QCOMPARE(interruptCli({"morph", man, bunny, "--frames", "2", "--out", early, "--features", "none", "--json", json},
                          [&] { return started.elapsed() > 1500; }, latency),
             4);
    qInfo("SIGINT during the sphere maps: exit code 4 after %.3f s", latency);
    QVERIFY(spheremorph::test::withinCancelBound(latency));
    QCOMPARE(reportStatus(json), std::string("cancelled"));
    QVERIFY(!QFileInfo::exists(early));

    // While frames are written (once the first is there): the frames on disk are whole, and fewer
    // than asked for.
    const QString hand = QString::fromStdString(spheremorph::test::samplePath("hand.off"));
    const QString cactus = QString::fromStdString(spheremorph::test::samplePath("cactus.off"));
    const std::string frames = dir + "/frames";
    const std::string first = frames + "/frame_0000.obj";
    QCOMPARE(interruptCli({"morph", hand, cactus, "--frames", "2000", "--out", QString::fromStdString(frames), "--features",
                           "none", "--json", json},
                          [&] { return fs::exists(first); }, latency),
             4);
    qInfo("SIGINT while writing frames: exit code 4 after %.3f s", latency);
    QVERIFY(spheremorph::test::withinCancelBound(latency));
    QCOMPARE(reportStatus(json), std::string("cancelled"));
    int written = 0;
    int faces = -1;
    for (const auto& e : fs::directory_iterator(frames)) {
      const std::string name = e.path().filename().string();
      QVERIFY2(name.rfind("frame_", 0) == 0 && e.path().extension() == ".obj", name.c_str());
      LoadOptions lo;
      lo.weldSeams = false;
      const Mesh frame = loadMesh(e.path().string(), lo).mesh;
      if (faces < 0) faces = frame.faceCount();
      QCOMPARE(frame.faceCount(), faces);
      ++written;
    }
    QVERIFY(written >= 1 && written < 2000);
  }
};

QTEST_GUILESS_MAIN(TestMorphCli)
#include "test_morph_cli.moc"
