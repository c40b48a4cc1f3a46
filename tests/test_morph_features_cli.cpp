// `spheremorph-cli morph --features auto` end to end: B is aligned to A automatically (the report's
// b_transform undoes a known similarity), pairs are honoured, and the last frame lies on aligned B.
#include "test_support.h"

#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <Eigen/Geometry>

using namespace spheremorph;

namespace {

// Runs `morph args`, checks its exit code, and returns the --json report (empty without one);
// its stderr goes to *stderrOut when given.
QJsonObject runMorph(const QStringList& args, int expectedExit, QString* stderrOut = nullptr) {
  QProcess p;
  p.start(SPHEREMORPH_CLI, QStringList{"morph"} + args);
  if (!p.waitForFinished(600000)) qFatal("morph did not finish");
  const QString err = QString::fromUtf8(p.readAllStandardError());
  if (stderrOut) *stderrOut = err;
  if (p.exitCode() != expectedExit) qWarning("%s", qPrintable(err));
  [&] { QCOMPARE(p.exitCode(), expectedExit); }();
  const int json = static_cast<int>(args.indexOf("--json"));
  if (json < 0) return {};
  QFile f(args[json + 1]);
  f.open(QIODevice::ReadOnly);
  return QJsonDocument::fromJson(f.readAll()).object();
}

Eigen::Matrix4d matrixOf(const QJsonArray& rows) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = rows[r].toArray()[c].toDouble();
  return M;
}

} // namespace

class TestMorphFeaturesCli : public QObject {
  Q_OBJECT
private slots:
  // bull -> triceratops: the surfaces alone fit best with the triceratops turned round; the
  // extremity pairs choose the pose, and the command says so on stderr and in the report.
  void pairsChooseTheAmbiguousPose() {
    const std::string dir = test::makeTempDir("morph-guided");
    const QString json = QString::fromStdString(dir + "/report.json");
    QString err;
    const QJsonObject report = runMorph({QString::fromStdString(test::samplePath("bull.off")),
                                         QString::fromStdString(test::samplePath("triceratops.off")), "--frames", "2",
                                         "--out", QString::fromStdString(dir + "/frames"), "--json", json},
                                        0, &err);
    QVERIFY2(err.contains("B's pose follows the pairs") && !err.contains("alignment is uncertain"), qPrintable(err));
    const QJsonObject alignment = report["features_report"].toObject()["alignment"].toObject();
    QVERIFY(alignment["chosen_by_pairs"].toBool());
    QVERIFY(alignment["pairs_turn_deg"].toDouble() > 90);
  }

  // A moved copy of the cow is aligned back and mapped (--same-mesh map: by default a copy, having
  // the same faces, is paired by index).
  void alignsATransformedCopy() {
    const std::string dir = test::makeTempDir("morph-features");
    const core::Mesh cow = test::loadSample("cow.off");
    Eigen::Affine3d known = Eigen::Translation3d(3, -2, 5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                            Eigen::Scaling(1.7);
    core::saveMesh(core::transformedMesh(cow, known.matrix()), dir + "/cow_moved.off");
    const QString json = QString::fromStdString(dir + "/report.json");
    const QJsonObject report = runMorph({QString::fromStdString(test::samplePath("cow.off")),
                                         QString::fromStdString(dir + "/cow_moved.off"), "--frames", "2", "--out",
                                         QString::fromStdString(dir + "/frames"), "--features", "auto", "--json", json, "--same-mesh", "map"},
                                        0);
    const Eigen::Matrix4d recovered = matrixOf(report["b_transform"].toArray());
    // b_transform maps B back onto A: it must be the inverse of the transform applied.
    const Eigen::Matrix4d product = recovered * known.matrix();
    QVERIFY2((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() < 1e-3,
             qPrintable(QString("b_transform * known deviates by %1").arg((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff())));
    // The last frame is B after b_transform: the copy moved back onto cow, so every vertex of B
    // sits at the position of the cow vertex it was copied from.
    const core::Mesh last = core::loadMesh(dir + "/frames/frame_0001.obj").mesh;
    const QJsonArray bToMerged = report["b_vertex_to_merged"].toArray();
    QCOMPARE(bToMerged.size(), qsizetype(cow.vertexCount()));
    double worst = 0;
    for (int v = 0; v < cow.vertexCount(); ++v)
      worst = std::max(worst, (last.V.row(bToMerged[v].toInt()) - cow.V.row(v)).norm());
    QVERIFY2(worst < 1e-3 * core::boundingBoxDiagonal(cow.V), qPrintable(QString::number(worst)));
    const QJsonObject fm = report["low_distortion_map"].toObject();
    QVERIFY(fm["pairs_used"].toInt() > 0);
    QCOMPARE(fm["flipped"].toInt(), 0);
    QVERIFY(fm["unmet_pairs"].toArray().isEmpty());
  }
  void featuresAreOnByDefault() {
    // No --features: the feature-based pipeline runs (issue 16), so B, moved by a known similarity,
    // is aligned back onto A, and the report says "auto".
    const std::string dir = test::makeTempDir("morph-default");
    const core::Mesh cow = test::loadSample("cow.off");
    Eigen::Affine3d known = Eigen::Translation3d(-1, 4, 2) * Eigen::AngleAxisd(1.1, Eigen::Vector3d(0, 1, 1).normalized()) *
                            Eigen::Scaling(0.6);
    core::saveMesh(core::transformedMesh(cow, known.matrix()), dir + "/cow_moved.off");
    const QString json = QString::fromStdString(dir + "/report.json");
    const QJsonObject report = runMorph({QString::fromStdString(test::samplePath("cow.off")),
                                         QString::fromStdString(dir + "/cow_moved.off"), "--frames", "2", "--out",
                                         QString::fromStdString(dir + "/frames"), "--json", json, "--same-mesh", "map"},
                                        0);
    QCOMPARE(report["features"].toString(), QString("auto"));
    QVERIFY(report.contains("features_report"));
    QCOMPARE(report["map"].toString(), QString("low-distortion"));
    QCOMPARE(report["features_report"].toObject()["pairs"].toObject()["method"].toString(), QString("extremities"));
    QVERIFY(report["low_distortion_map"].toObject()["pairs_used"].toInt() > 0);
    const Eigen::Matrix4d product = matrixOf(report["b_transform"].toArray()) * known.matrix();
    QVERIFY2((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() < 1e-3,
             qPrintable(QString::number((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff())));
  }
  void givenLandmarksWithoutFeatures() {
    // Issue 13 item 5: --features none --landmarks A B runs the inter-surface map for the given
    // pairs only: no automatic analysis or alignment, B as loaded, both pairs used and exact.
    const std::string dir = test::makeTempDir("morph-landmarks-none");
    for (const char* name : {"a.txt", "b.txt"}) {
      QFile f(QString::fromStdString(dir + "/" + name));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(name[0] == 'a' ? "10\n500\n" : "40\n600\n");
    }
    const QString json = QString::fromStdString(dir + "/report.json");
    const QJsonObject report = runMorph({QString::fromStdString(test::samplePath("hand.off")),
                                         QString::fromStdString(test::samplePath("cactus.off")), "--frames", "2", "--out",
                                         QString::fromStdString(dir + "/frames"), "--features", "none", "--landmarks",
                                         QString::fromStdString(dir + "/a.txt"), QString::fromStdString(dir + "/b.txt"),
                                         "--json", json},
                                        0);
    QCOMPARE(report["features"].toString(), QString("none"));
    QVERIFY(!report.contains("features_report"));
    QVERIFY(matrixOf(report["b_transform"].toArray()) == Eigen::Matrix4d::Identity());
    const QJsonObject fm = report["low_distortion_map"].toObject();
    QCOMPARE(fm["pairs_used"].toInt(), 2);
    QCOMPARE(fm["flipped"].toInt(), 0);
    QVERIFY(fm["unmet_pairs"].toArray().isEmpty());
    for (const auto& p : fm["pairs"].toArray()) QVERIFY(p.toObject()["angle_rad"].toDouble() <= 1e-9);
  }
  void manualPairsFromCsv() {
    // Manual pairs only (hand -> cactus, 36 degrees apart after the free rotation): with room to
    // bend (epsilon 15) each pair ends within 0.5 degrees; with epsilon 5 (measured: both solvers
    // stop at 4.11 degrees) and 0.01 they cannot, and every pair left farther apart is named.
    const std::string dir = test::makeTempDir("morph-pairs");
    {
      QFile f(QString::fromStdString(dir + "/pairs.csv"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("a_vertex,b_vertex,name\n10,40,one\n500,600,two\n");
    }
    for (const char* eps : {"15", "5", "0.01"}) {
      const QString json = QString::fromStdString(dir + "/report.json");
      const QJsonObject report = runMorph({QString::fromStdString(test::samplePath("hand.off")),
                                           QString::fromStdString(test::samplePath("cactus.off")), "--frames", "2", "--out",
                                           QString::fromStdString(dir + "/frames"), "--features",
                                           QString::fromStdString(dir + "/pairs.csv"), "--map", "thesis", "--epsilon-deg", eps, "--json", json},
                                          0);
      const QJsonObject fm = report["feature_map"].toObject();
      QCOMPARE(fm["pairs_used"].toInt(), 2);
      QCOMPARE(fm["flipped"].toInt(), 0);
      QVERIFY(fm["max_edge_change_deg"].toDouble() <= QString(eps).toDouble());
      const QJsonArray unreachable = fm["unreachable_manual_pairs"].toArray();
      for (const auto& u : unreachable) QVERIFY(u.toObject()["angle_deg"].toDouble() > 0.5);
      if (QString(eps) == "15") {
        QVERIFY2(unreachable.isEmpty(), qPrintable(fm["message"].toString()));
        QVERIFY2(fm["max_angle_after_deg"].toDouble() <= 0.5, qPrintable(fm["message"].toString()));
      } else {
        // Pairs not listed are within 0.5 degrees: the largest angle is a listed one, or within 0.5.
        double listedMax = 0;
        for (const auto& u : unreachable) listedMax = std::max(listedMax, u.toObject()["angle_deg"].toDouble());
        QVERIFY(fm["max_angle_after_deg"].toDouble() <= 0.5 || fm["max_angle_after_deg"].toDouble() == listedMax);
        QVERIFY(!unreachable.isEmpty());
        qInfo("epsilon %s: %d of 2 pairs reported unreachable, max %.3f deg", eps, int(unreachable.size()),
              fm["max_angle_after_deg"].toDouble());
      }
    }
  }
  void featureSolverIsSelectable() {
    // --feature-solver ipopt runs the reference optimiser on the same problem (hand -> cactus, two
    // manual pairs, room to bend): the report names it and its map is fold-free. A name that is not a
    // solver is a usage error (exit 1, like --format) that names the flag and the value.
    const std::string dir = test::makeTempDir("morph-feature-solver");
    {
      QFile f(QString::fromStdString(dir + "/pairs.csv"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("a_vertex,b_vertex,name\n10,40,one\n500,600,two\n");
    }
    const QStringList common{QString::fromStdString(test::samplePath("hand.off")),
                             QString::fromStdString(test::samplePath("cactus.off")), "--frames", "2", "--out",
                             QString::fromStdString(dir + "/frames"), "--features",
                             QString::fromStdString(dir + "/pairs.csv"), "--map", "thesis", "--epsilon-deg", "15"};
    const QString json = QString::fromStdString(dir + "/report.json");
    const QJsonObject report = runMorph(common + QStringList{"--feature-solver", "ipopt", "--json", json}, 0);
    const QJsonObject fm = report["feature_map"].toObject();
    QCOMPARE(fm["solver"].toString(), QString("ipopt"));
    QCOMPARE(fm["pairs_used"].toInt(), 2);
    QCOMPARE(fm["flipped"].toInt(), 0);
    QVERIFY(fm["max_edge_change_deg"].toDouble() <= 15.0);
    QVERIFY2(fm["max_angle_after_deg"].toDouble() < fm["max_angle_before_deg"].toDouble(), qPrintable(fm["message"].toString()));

    QProcess p;
    p.start(SPHEREMORPH_CLI, QStringList{"morph"} + common + QStringList{"--feature-solver", "simplex"});
    QVERIFY(p.waitForFinished(60000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitCode(), 1);
    QVERIFY2(err.contains("unknown --feature-solver 'simplex' (barrier or ipopt)"), qPrintable(err));
  }
  // --auto-pairs picks how --features auto pairs; the report names it. An unknown name, or the flag
  // without automatic features, is a usage error.
  void autoPairMethodIsSelectable() {
    const std::string dir = test::makeTempDir("morph-auto-pairs");
    const QStringList common{QString::fromStdString(test::samplePath("cow.off")),
                             QString::fromStdString(test::samplePath("triceratops.off")), "--frames", "2", "--out",
                             QString::fromStdString(dir + "/frames")};
    const QString json = QString::fromStdString(dir + "/report.json");
    const QJsonObject report = runMorph(common + QStringList{"--auto-pairs", "feature-points", "--json", json}, 0);
    const QJsonObject pairs = report["features_report"].toObject()["pairs"].toObject();
    QCOMPARE(pairs["method"].toString(), QString("feature-points"));
    QVERIFY(pairs["auto"].toInt() > 0);
    const std::pair<QStringList, QString> bad[] = {
        {{"--auto-pairs", "nearest"}, "unknown --auto-pairs 'nearest' (extremities or feature-points)"},
        {{"--features", "none", "--auto-pairs", "extremities"}, "--auto-pairs chooses how --features auto pairs"}};
    for (const auto& [flags, message] : bad) {
      QProcess p;
      p.start(SPHEREMORPH_CLI, QStringList{"morph"} + common + flags);
      QVERIFY(p.waitForFinished(60000));
      const QString err = QString::fromUtf8(p.readAllStandardError());
      QCOMPARE(p.exitCode(), 1);
      QVERIFY2(err.contains(message), qPrintable(err));
    }
  }

  void badPairsFileIsBadInput() {
    const std::string dir = test::makeTempDir("morph-badpairs");
    {
      QFile f(QString::fromStdString(dir + "/pairs.csv"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("a_vertex,b_vertex\n10,99999999\n");
    }
    runMorph({QString::fromStdString(test::samplePath("hand.off")), QString::fromStdString(test::samplePath("cactus.off")),
              "--frames", "2", "--out", QString::fromStdString(dir + "/frames"), "--features",
              QString::fromStdString(dir + "/pairs.csv")},
             2);
  }
  // A pairs file with a header and no pairs (as the window exports an empty table) is read, and
  // the command says that it uses none.
  void emptyPairsFileIsNamed() {
    const std::string dir = test::makeTempDir("morph-emptypairs");
    const QString csv = QString::fromStdString(dir + "/pairs.csv");
    {
      QFile f(csv);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("a_vertex,b_vertex,name,origin,enabled\n");
    }
    QString err;
    runMorph({QString::fromStdString(test::samplePath("hand.off")), QString::fromStdString(test::samplePath("cactus.off")),
              "--frames", "2", "--out", QString::fromStdString(dir + "/frames"), "--features", csv},
             0, &err);
    QVERIFY2(err.contains("pairs.csv: the file lists no pairs; the morph uses none"), qPrintable(err));
  }
};

QTEST_GUILESS_MAIN(TestMorphFeaturesCli)
#include "test_morph_features_cli.moc"
