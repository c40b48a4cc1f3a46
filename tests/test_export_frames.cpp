// Exporting a morph: OBJ/PLY frame sequences and a glTF 2.0 file with B as a morph target.
#include "core/common/json.h"
#include "core/export/morph_export.h"
#include "core/io/load_mesh.h"
#include "core/merge/merge_maps.h"
#include "core/merge/sphere_samples.h"
#include "core/mesh/primitives.h"
#include "core/morph/morph_path.h"
#include "support/test_support.h"

#include <QtTest>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace spheremorph::core;
namespace fs = std::filesystem;

namespace {

MergedMesh sampleMerged() {
  Mesh a = makeIcosphere(2);
  const MatX3d sa = a.V;
  a.V.col(0) *= 1.5;  // an ellipsoid
  const Mesh b = makeRandomSphereHull(180, 11);
  MergeResult r = mergeSphereMaps(a, sa, b, b.V, {});
  if (r.status != Status::Ok) qFatal("merge failed: %s", r.message.c_str());
  return r.merged;
}

std::string decodeBase64(const std::string& s) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : (c == '/' ? 63 : -1);
  };
  std::string out;
  unsigned buf = 0;
  int bits = 0;
  for (char c : s) {
    const int v = val(c);
    if (v < 0) break;
    buf = (buf << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buf >> bits) & 0xFF);
    }
  }
  return out;
}

std::string readFile(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().toStdString();
}

// Reads a float accessor of a glTF document into a #count x cols matrix.
Eigen::MatrixXd floatAccessor(const Json& doc, const std::string& buffer, int index, int cols) {
  const Json& acc = doc.at("accessors").at(index);
  const Json& view = doc.at("bufferViews").at(acc.at("bufferView").get<int>());
  const int count = acc.at("count").get<int>();
  const std::size_t offset = view.at("byteOffset").get<std::size_t>();
  Eigen::MatrixXd out(count, cols);
  for (int i = 0; i < count; ++i)
    for (int c = 0; c < cols; ++c) {
      float f;
      std::memcpy(&f, buffer.data() + offset + 4 * (static_cast<std::size_t>(i) * cols + c), 4);
      out(i, c) = f;
    }
  return out;
}

bool noTemporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return false;
  return true;
}

} // namespace

class TestExportFrames : public QObject {
  Q_OBJECT
private slots:
  void objFramesRoundTrip() { frames(FrameFormat::Obj); }
  void plyFramesRoundTrip() { frames(FrameFormat::Ply); }

  // Along a rigid path the glTF holds K key frames as K targets and an animation that plays them
  // in turn: target k is the path at t = k/K (to float precision), the weights are one-hot at the
  // key times, and the blend between keys stays within the reported deviation (at most 0.1 %).
  void gltfPlaysTheRigidPath() {
    const MergedMesh m = sampleMerged();
    const MorphPathResult built = buildMorphPath(m);
    QCOMPARE(built.status, Status::Ok);
    const std::string dir = spheremorph::test::makeTempDir("export-gltf-path");
    const std::string path = dir + "/morph.glb";
    const FrameExportResult written = writeGltfMorph(m, path, nullProgress(), built.path.get());
    QVERIFY(written.keyDeviation <= 1e-3);
    const int K = static_cast<int>(written.quality.size()) - 1;
    QVERIFY(K == 4 || K == 8 || K == 16 || K == 32);
    const std::string glb = readFile(path);
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    const Json doc = Json::parse(glb.substr(20, jsonLength));
    const std::string buffer = glb.substr(20 + jsonLength + 8);
    const Json& prim = doc.at("meshes").at(0).at("primitives").at(0);
    QCOMPARE(static_cast<int>(prim.at("targets").size()), K);
    const Eigen::MatrixXd base = floatAccessor(doc, buffer, prim.at("attributes").at("POSITION").get<int>(), 3);
    const double tol = 1e-6 * boundingBoxDiagonal(m.VB);
    for (int k : {1, K / 2, K}) {
      const int index = prim.at("targets").at(k - 1).at("POSITION").get<int>();
      const Eigen::MatrixXd key = base + floatAccessor(doc, buffer, index, 3);
      QVERIFY((key - Eigen::MatrixXd(built.path->positions(static_cast<double>(k) / K))).cwiseAbs().maxCoeff() < tol);
    }
    const Json& sampler = doc.at("animations").at(0).at("samplers").at(0);
    QCOMPARE(sampler.at("interpolation").get<std::string>(), std::string("LINEAR"));
    const Eigen::MatrixXd times = floatAccessor(doc, buffer, sampler.at("input").get<int>(), 1);
    const Eigen::MatrixXd weights = floatAccessor(doc, buffer, sampler.at("output").get<int>(), 1);
    QCOMPARE(times.rows(), Eigen::Index(K + 1));
    QCOMPARE(weights.rows(), Eigen::Index((K + 1) * K));
    for (int key = 0; key <= K; ++key)
      for (int target = 0; target < K; ++target)
        QCOMPARE(weights(key * K + target, 0), key == target + 1 ? 1.0 : 0.0);
    // The path's frames are measured: no face of this smooth morph turns over.
    for (const FrameQuality& q : written.quality) QCOMPARE(q.flipped, 0.0);
  }

  void gltfHoldsBAsMorphTarget() {
    const MergedMesh m = sampleMerged();
    const std::string dir = spheremorph::test::makeTempDir("export-gltf");
    const std::string path = dir + "/morph.gltf";
    writeGltfMorph(m, path);
    QVERIFY(noTemporaries(dir));
    const Json doc = Json::parse(readFile(path));
    QCOMPARE(doc.at("asset").at("version").get<std::string>(), std::string("2.0"));
    const std::string uri = doc.at("buffers").at(0).at("uri").get<std::string>();
    const std::string prefix = "data:application/octet-stream;base64,";
    QVERIFY(uri.rfind(prefix, 0) == 0);
    const std::string buffer = decodeBase64(uri.substr(prefix.size()));
    QCOMPARE(double(buffer.size()), doc.at("buffers").at(0).at("byteLength").get<double>());
    const Json& prim = doc.at("meshes").at(0).at("primitives").at(0);
    const int posIndex = prim.at("attributes").at("POSITION").get<int>();
    const int targetIndex = prim.at("targets").at(0).at("POSITION").get<int>();
    const Eigen::MatrixXd base = floatAccessor(doc, buffer, posIndex, 3);
    const Eigen::MatrixXd delta = floatAccessor(doc, buffer, targetIndex, 3);
    QCOMPARE(base.rows(), Eigen::Index(m.vertexCount()));
    const double tol = 1e-6 * boundingBoxDiagonal(m.VB);
    QVERIFY((base - Eigen::MatrixXd(m.VA)).cwiseAbs().maxCoeff() < tol);
    QVERIFY((base + delta - Eigen::MatrixXd(m.VB)).cwiseAbs().maxCoeff() < tol);
    // POSITION accessors need min/max.
    QVERIFY(doc.at("accessors").at(targetIndex).contains("min"));
    const Json& idx = doc.at("accessors").at(prim.at("indices").get<int>());
    QCOMPARE(idx.at("count").get<double>(), double(3 * m.faceCount()));
  }

  void rejectsTooFewFramesAndBadFolders() {
    const MergedMesh m = sampleMerged();
    bool threw = false;
    try {
      writeMeshFrames(m, 1, spheremorph::test::makeTempDir("export-one"), FrameFormat::Obj);
    } catch (const Error& e) {
      threw = e.status() == Status::BadInput;
    }
    QVERIFY(threw);
    threw = false;
    const std::string dir = spheremorph::test::makeTempDir("export-file");
    const std::string notADir = dir + "/plain-file";
    { std::ofstream(notADir) << "x"; }
    try {
      writeMeshFrames(m, 2, notADir, FrameFormat::Ply);
    } catch (const Error& e) {
      threw = e.status() == Status::Failed;
    }
    QVERIFY(threw);
  }

private:
  void frames(FrameFormat format) {
    const MergedMesh m = sampleMerged();
    const std::string dir = spheremorph::test::makeTempDir("export-frames");
    const FrameExportResult r = writeMeshFrames(m, 4, dir, format);
    QCOMPARE(r.status, Status::Ok);
    QCOMPARE(int(r.files.size()), 4);
    QCOMPARE(fs::path(r.files[0]).filename().string(), frameFileName(0, format));
    QVERIFY(fs::path(r.files[3]).filename().string() == (format == FrameFormat::Obj ? "frame_0003.obj" : "frame_0003.ply"));
    QVERIFY(noTemporaries(dir));
    LoadOptions lo;
    lo.weldSeams = false;
    const double diag = boundingBoxDiagonal(m.VA);
    for (int i = 0; i < 4; ++i) {
      const Mesh f = loadMesh(r.files[i], lo).mesh;
      QCOMPARE(f.vertexCount(), m.vertexCount());
      QVERIFY(f.F == m.F);
      const double t = i / 3.0;
      const MatX3d expected = (1 - t) * m.VA + t * m.VB;
      // OBJ keeps 17 digits; binary PLY stores what the writer chose (float or double).
      QVERIFY((f.V - expected).cwiseAbs().maxCoeff() <= 1e-6 * diag);
      if (i == 0 && format == FrameFormat::Obj) QVERIFY((f.V - m.VA).cwiseAbs().maxCoeff() <= 1e-15 * diag);
    }
  }
};

QTEST_GUILESS_MAIN(TestExportFrames)
#include "test_export_frames.moc"
