// Project files as data: a full round trip, files the first JSON writer saved, clear named errors for
// malformed projects, and paths stored relative to the project's folder.
#include "core/common/status.h"
#include "core/io/project_file.h"

#include <QtTest>

using namespace spheremorph::core;

namespace {

// The message of the BadInput error decodeProject() throws for `text` ("" when it accepts it).
std::string rejection(const std::string& text) {
  try {
    decodeProject(text, "p.smproj");
  } catch (const Error& e) {
    return e.status() == Status::BadInput ? e.what() : std::string("wrong status: ") + e.what();
  }
  return {};
}

const std::string kMinimal = R"({"format": "spheremorph-project", "version": 1, "model_a": "a.off", "model_b": "b.off")";

// A project with every field set away from its default.
ProjectFile fullProject() {
  ProjectFile p;
  p.modelA = "meshes/cow.off";
  p.modelB = "/abs/bull.off";
  p.options.initialMap = InitialMapMethod::Thermal;
  p.options.orientationEpsilon = 0.003;
  p.options.featureEpsilonDeg = 1.25;
  p.options.features = false;
  p.options.autoPairs = false;
  p.options.frameCount = 12;
  p.options.map = InterSurfaceMethod::Thesis;
  p.options.maxError = 0.0015;
  p.pairsEdited = true;
  p.pairs.pairs.push_back({3, 7, PairOrigin::Auto, false, ""});
  p.pairs.pairs.push_back({10, 2, PairOrigin::Manual, true, "left \"ear\", tip"});
  p.view = "features";
  p.t = 0.375;
  p.hasCamera = true;
  p.camera.target = {0.5, -1, 2};
  p.camera.distance = 4.5;
  p.camera.rotation = {0.5, 0.5, -0.5, 0.5};
  return p;
}

// fullProject() as the first JSON writer (before nlohmann-json) saved it: 17 significant digits,
// whole numbers without ".0", two newlines at the end. Defined after the test class: moc misreads
// the \" inside a raw string, and would miss a class that follows it.
std::string firstWriterFile();

} // namespace

class TestProjectFile : public QObject {
  Q_OBJECT
private slots:
  void roundTripKeepsEverything() {
    const ProjectFile p = fullProject();
    const ProjectFile back = decodeProject(encodeProject(p));
    QVERIFY(back == p);
  }

  // Files without "auto_pair_method" (all before it) get the default; an unknown one is refused.
  void autoPairMethodRoundTrips() {
    ProjectFile p = fullProject();
    QCOMPARE(p.options.pairMethod, AutoPairMethod::Extremities);
    p.options.pairMethod = AutoPairMethod::FeaturePoints;
    QVERIFY(decodeProject(encodeProject(p)) == p);
    std::string text = encodeProject(p);
    text.replace(text.find("feature-points"), 14, "nearest");
    QVERIFY_THROWS_EXCEPTION(Error, decodeProject(text));
  }

  void filesOfTheFirstWriterStillLoad() {
    QVERIFY(decodeProject(firstWriterFile()) == fullProject());
  }

  // Files without "overlay" (all before it) get the relaxed overlay; "exact" round-trips; an
  // unknown one is refused.
  void overlayRoundTrips() {
    ProjectFile p = fullProject();
    QVERIFY(p.options.relaxOverlay);
    QVERIFY(decodeProject(firstWriterFile()).options.relaxOverlay);
    p.options.relaxOverlay = false;
    const std::string text = encodeProject(p);
    QVERIFY(text.find("\"overlay\": \"exact\"") != std::string::npos);
    QVERIFY(decodeProject(text) == p);
    std::string bad = text;
    bad.replace(bad.find("\"exact\""), 7, "\"loose\"");
    QVERIFY_THROWS_EXCEPTION(Error, decodeProject(bad));
  }

  // Files without "same_mesh" (all before it) pair same meshes by index; "map" round-trips; an
  // unknown one is refused.
  void sameMeshRoundTrips() {
    ProjectFile p = fullProject();
    QVERIFY(decodeProject(firstWriterFile()).options.sameMeshByIndex);
    p.options.sameMeshByIndex = false;
    const std::string text = encodeProject(p);
    QVERIFY(text.find("\"same_mesh\": \"map\"") != std::string::npos);
    QVERIFY(decodeProject(text) == p);
    std::string bad = text;
    bad.replace(bad.find("\"map\","), 6, "\"nope\",");
    QVERIFY_THROWS_EXCEPTION(Error, decodeProject(bad));
  }

  void bytesThatAreNotUtf8AreReplacedNotFatal() {
    ProjectFile p = fullProject();
    p.modelA = "caf\xe9.off";  // Latin-1
    QCOMPARE(decodeProject(encodeProject(p)).modelA, std::string("caf\xef\xbf\xbd.off"));  // U+FFFD
  }

  void defaultsFillWhatIsMissing() {
    const ProjectFile p = decodeProject(kMinimal + "}");
    QCOMPARE(p.modelA, std::string("a.off"));
    QVERIFY(p.options == PipelineOptions{});
    QVERIFY(p.pairs.pairs.empty());
    QVERIFY(!p.pairsEdited);
    QVERIFY(!p.hasCamera);
  }

  void malformedProjectsAreNamed() {
    QVERIFY(rejection("").starts_with("p.smproj: not a project file ("));
    const std::string truncated = rejection("{\"format\": ");
    QVERIFY(truncated.starts_with("p.smproj: not a project file ("));
    QVERIFY2(truncated.find("at line 1, column 12") != std::string::npos, truncated.c_str());  // where it is wrong
    QCOMPARE(rejection("[1, 2]"), std::string("p.smproj: is not an object"));
    QCOMPARE(rejection(R"({"format": "other"})"), std::string("p.smproj: is not a Spheremorph project (no \"format\": \"spheremorph-project\")"));
    QCOMPARE(rejection(R"({"format": "spheremorph-project", "version": 9, "model_a": "a", "model_b": "b"})"),
             std::string("p.smproj: was written by a newer Spheremorph (project version 9)"));
    QCOMPARE(rejection(R"({"format": "spheremorph-project", "version": 1, "model_a": "a"})"),
             std::string("p.smproj: must name both models ('model_a' and 'model_b')"));
    QCOMPARE(rejection(kMinimal + R"(, "model_a": 3})"), std::string("p.smproj: 'model_a' must be a string"));
    QCOMPARE(rejection(kMinimal + R"(, "options": {"initial_map": "magic"}})"),
             std::string("p.smproj: options: unknown 'initial_map' \"magic\""));
    QCOMPARE(rejection(kMinimal + R"(, "options": {"frame_count": 2.5}})"),
             std::string("p.smproj: options: 'frame_count' must be a whole number from 2 to 100000"));
    QCOMPARE(rejection(kMinimal + R"(, "options": {"feature_epsilon_deg": -1}})"),
             std::string("p.smproj: options: 'feature_epsilon_deg' must lie in (0, 90]"));
    QCOMPARE(rejection(kMinimal + R"(, "pairs": {}})"), std::string("p.smproj: 'pairs' must be an array"));
    QCOMPARE(rejection(kMinimal + R"(, "pairs": [{"a": 1, "b": 2}, {"a": 1}]})"),
             std::string("p.smproj: pair 2: needs the vertex indices 'a' and 'b'"));
    QCOMPARE(rejection(kMinimal + R"(, "pairs": [{"a": -4, "b": 2}]})"),
             std::string("p.smproj: pair 1: 'a' must be a whole number from 0 to 1073741824"));
    QCOMPARE(rejection(kMinimal + R"(, "pairs": [{"a": 1, "b": 2, "origin": "robot"}]})"),
             std::string("p.smproj: pair 1: 'origin' must be \"auto\" or \"manual\""));
    QCOMPARE(rejection(kMinimal + R"(, "view": {"t": 2}})"), std::string("p.smproj: view: 't' must lie in [0, 1]"));
    QCOMPARE(rejection(kMinimal + R"(, "view": {"camera": {"target": [1, 2]}}})"),
             std::string("p.smproj: camera: 'target' must be an array of 3 numbers"));
    QCOMPARE(rejection(kMinimal + R"(, "view": {"camera": {"distance": 0}}})"),
             std::string("p.smproj: camera: 'distance' must be positive"));
  }

  void pathsAreRelativeInsideTheProjectFolder() {
    QCOMPARE(pathRelativeTo("/data/proj/meshes/cow.off", "/data/proj"), std::string("meshes/cow.off"));
    QCOMPARE(pathRelativeTo("/data/other/cow.off", "/data/proj"), std::string("/data/other/cow.off"));
    QCOMPARE(pathResolvedFrom("meshes/cow.off", "/data/proj"), std::string("/data/proj/meshes/cow.off"));
    QCOMPARE(pathResolvedFrom("/x/cow.off", "/data/proj"), std::string("/x/cow.off"));
  }
};

namespace {

std::string firstWriterFile() {
  return R"({
  "format": "spheremorph-project",
  "version": 1,
  "model_a": "meshes/cow.off",
  "model_b": "/abs/bull.off",
  "options": {
    "initial_map": "thermal",
    "orientation_epsilon": 0.0030000000000000001,
    "feature_epsilon_deg": 1.25,
    "features": false,
    "auto_pairs": false,
    "path": "rigid",
    "map": "thesis",
    "max_error": 0.0015,
    "frame_count": 12
  },
  "pairs_edited": true,
  "pairs": [
    {
      "a": 3,
      "b": 7,
      "origin": "auto",
      "enabled": false
    },
    {
      "a": 10,
      "b": 2,
      "origin": "manual",
      "enabled": true,
      "name": "left \"ear\", tip"
    }
  ],
  "view": {
    "name": "features",
    "t": 0.375,
    "camera": {
      "target": [
        0.5,
        -1,
        2
      ],
      "distance": 4.5,
      "rotation": [
        0.5,
        0.5,
        -0.5,
        0.5
      ]
    }
  }
}

)";
}

} // namespace

QTEST_GUILESS_MAIN(TestProjectFile)
#include "test_project_file.moc"
