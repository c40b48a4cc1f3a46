// Feature pairs as data: CSV round trip, MeshLab .pp and index-list landmarks, and clear errors
// (file:line N) for malformed files.
#include "core/common/status.h"
#include "core/features/feature_pairs.h"
#include "core/mesh/primitives.h"
#include "test_support.h"

#include <QtTest>

#include <fstream>

using namespace spheremorph;
using namespace spheremorph::core;

namespace {

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message of the BadInput error `f` throws ("" when it does not throw one).
template <class Fn> std::string badInputMessage(Fn f) {
  try {
    f();
  } catch (const Error& e) {
    return e.status() == Status::BadInput ? e.what() : std::string("wrong status: ") + e.what();
  }
  return {};
}

} // namespace

class TestFeaturesPairs : public QObject {
  Q_OBJECT
private slots:
  void csvRoundTrip() {
    FeaturePairs p;
    p.pairs.push_back({1, 2, PairOrigin::Manual, true, "left ear"});
    p.pairs.push_back({30, 4, PairOrigin::Auto, false, ""});
    p.pairs.push_back({5, 6, PairOrigin::Manual, true, "nose, \"tip\""});
    const std::string path = test::makeTempDir("pairs") + "/pairs.csv";
    writePairsCsv(p, path);
    QCOMPARE(readPairsCsv(path, 100, 100), p);
    QCOMPARE(p.enabledCount(), 2);
  }

  void csvMinimalForms() {
    const FeaturePairs p = parsePairsCsv("# comment\n\n3,4\n 5 , 6 , tail \n", "x.csv", 10, 10);
    QCOMPARE(static_cast<int>(p.pairs.size()), 2);
    QCOMPARE(p.pairs[0].a, 3);
    QCOMPARE(p.pairs[1].b, 6);
    QCOMPARE(p.pairs[1].name, std::string("tail"));
    QCOMPARE(p.pairs[1].origin, PairOrigin::Manual);
    QVERIFY(p.pairs[1].enabled);
    // Another program's header and Windows line ends.
    const FeaturePairs q = parsePairsCsv("A , B,label\r\n3,4\r\n", "x.csv", 10, 10);
    QCOMPARE(static_cast<int>(q.pairs.size()), 1);
    QCOMPARE(q.pairs[0].b, 4);
  }

  void csvErrorsNameFileAndLine() {
    const struct {
      const char* text;
      const char* expect;
    } cases[] = {
        {"a_vertex,b_vertex\n1,2\nx,3\n", "x.csv:line 3: a_vertex 'x' is not a non-negative integer"},
        {"1\n", "x.csv:line 1: expected a_vertex,b_vertex"},
        {"1,2\n1,-2\n", "x.csv:line 2: b_vertex '-2' is not a non-negative integer"},
        {"1,99\n", "x.csv:line 1: vertex 99 of model B does not exist (the model has 10 vertices)"},
        {"1,2,\"open\n", "x.csv:line 1: unterminated quote"},
        {"1,2,n,sometimes\n", "x.csv:line 1: origin 'sometimes'"},
        {"1,2,n,auto,maybe\n", "x.csv:line 1: enabled 'maybe'"},
        {"1,2,3,4,5,6\n", "x.csv:line 1: expected"},
        {"1.5,2\n", "x.csv:line 1: a_vertex '1.5'"},
        {"x,3\n1,2\n", "x.csv:line 1: a_vertex 'x' is not a non-negative integer"},
        {"a,b\nc,d\n", "x.csv:line 2: a_vertex 'c'"},
    };
    for (const auto& c : cases) {
      const std::string m = badInputMessage([&] { parsePairsCsv(c.text, "x.csv", 10, 10); });
      QVERIFY2(m.rfind(c.expect, 0) == 0, qPrintable(QString("%1 -> '%2'").arg(c.text, m.c_str())));
    }
    QVERIFY(badInputMessage([] { readPairsCsv("/nonexistent/pairs.csv"); }).find("cannot be opened") != std::string::npos);
  }

  void meshLabPickedPointsPairByName() {
    const Mesh a = makeOctahedron();
    Mesh b = makeOctahedron();
    b.V *= 2.0;
    const std::string dir = test::makeTempDir("pp");
    const std::string pa = writeFile(dir, "a.pp",
                                     "<!DOCTYPE PickedPoints>\n<PickedPoints>\n <DocumentData>\n  <DataFileName name=\"a.ply\"/>\n"
                                     " </DocumentData>\n <point x=\"1\" y=\"0.01\" z=\"0\" active=\"1\" name=\"tip\"/>\n"
                                     " <point x=\"0\" y=\"0\" z=\"-0.9\" active=\"0\" name=\"bottom\"/>\n"
                                     " <!-- <point x=\"0\" y=\"1\" z=\"0\" name=\"commented\"/> -->\n"
                                     " <point x='0' y='1' z='0' name='only in a'/>\n</PickedPoints>\n");
    const std::string pb = writeFile(dir, "b.pp",
                                     "<PickedPoints>\n <point name=\"bottom\" x=\"0\" y=\"0\" z=\"-2\"/>\n"
                                     " <point name=\"tip\" x=\"2\" y=\"0\" z=\"0\"/>\n</PickedPoints>\n");
    const FeaturePairs p = importLandmarks(pa, a, pb, b);
    QCOMPARE(static_cast<int>(p.pairs.size()), 2);
    QCOMPARE(p.pairs[0].name, std::string("tip"));
    QCOMPARE(p.pairs[0].a, nearestVertex(a, Eigen::Vector3d(1, 0, 0)));
    QCOMPARE(p.pairs[0].b, nearestVertex(b, Eigen::Vector3d(2, 0, 0)));
    QVERIFY(p.pairs[0].enabled);
    QCOMPARE(p.pairs[1].name, std::string("bottom"));
    QVERIFY(!p.pairs[1].enabled);
    QCOMPARE(p.pairs[1].origin, PairOrigin::Manual);
  }

  void meshLabErrors() {
    const struct {
      const char* text;
      const char* expect;
    } cases[] = {
        {"<PickedPoints>\n<point x=\"1\" y=\"2\"/>\n</PickedPoints>", "a.pp:line 2: <point> has no z coordinate"},
        {"<PickedPoints>\n\n<point x=\"1\" y=\"nan\" z=\"0\"/>", "a.pp:line 3: coordinate y='nan' is not a finite number"},
        {"<PickedPoints>\n<point x=1 y=\"2\" z=\"3\"/>", "a.pp:line 2: the value of attribute 'x' is not quoted"},
        {"<PickedPoints>\n<point x=\"1\" y=\"2\" z=\"3\"", "a.pp:line 2: <point> element is not closed"},
        {"<PickedPoints>\n<point x=\"1\" y=\"2\" z=\"3\" active=\"yes\"/>", "a.pp:line 2: active='yes'"},
        {"hello\nworld\n", "a.pp:line 3: no <point .../> elements"},
        {"", "a.pp:line 1: no <point"},
    };
    for (const auto& c : cases) {
      const std::string m = badInputMessage([&] { parsePickedPoints(c.text, "a.pp"); });
      QVERIFY2(m.rfind(c.expect, 0) == 0, qPrintable(QString("%1 -> '%2'").arg(c.text, m.c_str())));
    }
  }

  void indexListsPairByOrder() {
    const Mesh a = makeIcosphere(1), b = makeIcosphere(1);
    const std::string dir = test::makeTempDir("lk");
    const std::string la = writeFile(dir, "a.txt", "# landmarks\n3\nlk 7\n\n11\n");
    const std::string lb = writeFile(dir, "b.txt", "lk 4\r\n8\r\nlk 12\r\n");
    const FeaturePairs p = importLandmarks(la, a, lb, b);
    QCOMPARE(static_cast<int>(p.pairs.size()), 3);
    QCOMPARE(p.pairs[1].a, 7);
    QCOMPARE(p.pairs[1].b, 8);
    QCOMPARE(p.pairs[2].a, 11);
    QCOMPARE(p.pairs[2].b, 12);
    const std::string shortList = writeFile(dir, "c.txt", "1\n2\n");
    QVERIFY(badInputMessage([&] { importLandmarks(la, a, shortList, b); }).find("same length") != std::string::npos);
    const std::string pp = writeFile(dir, "d.pp", "<PickedPoints><point x=\"0\" y=\"0\" z=\"1\" name=\"n\"/></PickedPoints>");
    QVERIFY(badInputMessage([&] { importLandmarks(la, a, pp, b); }).find("same kind") != std::string::npos);
  }

  void indexListErrors() {
    const struct {
      const char* text;
      const char* expect;
    } cases[] = {
        {"1\nlk\n", "l.txt:line 2: 'lk' is not a vertex index"},
        {"1\n2 3\n", "l.txt:line 2: '2 3' is not a vertex index"},
        {"1\n500\n", "l.txt:line 2: vertex 500 does not exist (the model has 42 vertices)"},
        {"-4\n", "l.txt:line 1: '-4'"},
        {"# nothing\n", "l.txt:line 1: no landmark indices"},
    };
    for (const auto& c : cases) {
      const std::string m = badInputMessage([&] { parseLandmarkIndices(c.text, "l.txt", 42); });
      QVERIFY2(m.rfind(c.expect, 0) == 0, qPrintable(QString("%1 -> '%2'").arg(c.text, m.c_str())));
    }
  }

  void garbageNeverCrashes() {
    // Random bytes through every reader: a BadInput error or a result, never a crash.
    std::uint32_t seed = 12345;
    for (int round = 0; round < 300; ++round) {
      std::string text;
      const int len = round % 97;
      for (int i = 0; i < len; ++i) {
        seed = seed * 1664525u + 1013904223u;
        const char alphabet[] = "0123456789,\"\n <>=/pointxyzlk-.#e\r\t'";
        text += alphabet[(seed >> 16) % (sizeof(alphabet) - 1)];
      }
      for (int which = 0; which < 3; ++which) {
        try {
          if (which == 0) parsePairsCsv(text, "r.csv", 50, 50);
          if (which == 1) parsePickedPoints(text, "r.pp");
          if (which == 2) parseLandmarkIndices(text, "r.txt", 50);
        } catch (const Error& e) {
          QCOMPARE(e.status(), Status::BadInput);
          QVERIFY(std::string(e.what()).find(":line ") != std::string::npos);
        }
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestFeaturesPairs)
#include "test_features_pairs.moc"
