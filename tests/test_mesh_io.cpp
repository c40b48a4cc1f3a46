// Reading and writing every supported format on real files (CGAL samples and fixtures written here).
#include "test_support.h"

#include "core/common/status.h"
#include "core/io/load_mesh.h"
#include "core/io/save_mesh.h"
#include "core/mesh/primitives.h"
#include "core/mesh/tangents.h"
#include "core/mesh/validate.h"

#include <QImage>
#include <QFile>
#include <QtTest>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace spheremorph;

namespace {

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string writeAndPath(const std::string& dir, const std::string& name, const std::string& text) {
  writeText(dir + "/" + name, text);
  return dir + "/" + name;
}

// A minimal 3DS file: MAIN3DS > EDIT3DS > NAMED_OBJECT > TRIMESH > VERTICES + FACES.
std::string make3ds(const core::Mesh& m) {
  auto u16 = [](std::string& s, std::uint16_t v) { s.append(reinterpret_cast<const char*>(&v), 2); };
  auto u32 = [](std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); };
  auto chunk = [&](std::uint16_t id, const std::string& body) {
    std::string c;
    u16(c, id);
    u32(c, static_cast<std::uint32_t>(6 + body.size()));
    return c + body;
  };
  std::string verts;
  u16(verts, static_cast<std::uint16_t>(m.V.rows()));
  for (int i = 0; i < m.V.rows(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float f = static_cast<float>(m.V(i, c));
      verts.append(reinterpret_cast<const char*>(&f), 4);
    }
  std::string faces;
  u16(faces, static_cast<std::uint16_t>(m.F.rows()));
  for (int f = 0; f < m.F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) u16(faces, static_cast<std::uint16_t>(m.F(f, c)));
    u16(faces, 0);
  }
  const std::string trimesh = chunk(0x4100, chunk(0x4110, verts) + chunk(0x4120, faces));
  const std::string object = chunk(0x4000, std::string("ball") + '\0' + trimesh);
  return chunk(0x4D4D, chunk(0x3D3D, object));
}

void expectSameGeometry(const core::Mesh& a, const core::Mesh& b, double tol) {
  QCOMPARE(a.vertexCount(), b.vertexCount());
  QCOMPARE(a.faceCount(), b.faceCount());
  QVERIFY((a.V - b.V).cwiseAbs().maxCoeff() <= tol);
  QVERIFY(a.F == b.F);
}

} // namespace

class TestMeshIo : public QObject {
  Q_OBJECT
private slots:
  void offSample() {
    const auto r = core::loadMesh(test::samplePath("cow.off"));
    QCOMPARE(r.format, std::string("off"));
    QCOMPARE(r.mesh.vertexCount(), 2904);
    QCOMPARE(r.mesh.faceCount(), 5804);
    QCOMPARE(r.mesh.name, std::string("cow.off"));
  }
  void offQuadsAreTriangulated() {
    const auto r = core::loadMesh(test::samplePath("cube_quad.off"));
    QCOMPARE(r.mesh.faceCount(), 12);
    QVERIFY(!r.notes.empty());
    QVERIFY(core::validateMesh(r.mesh).genus0);
  }
  void offWithColoursAndComments() {
    const auto r = core::loadMesh(test::samplePath("mesh_with_colors.off"));
    QCOMPARE(r.mesh.vertexCount(), 8);
  }
  void plySamplesAsciiAndBinary() {
    const auto ascii = core::loadMesh(test::samplePath("sphere.ply"));
    QCOMPARE(ascii.mesh.faceCount(), 320);
    const std::string dir = test::makeTempDir("io-ply");
    core::saveMesh(ascii.mesh, dir + "/sphere_bin.ply");
    const auto binary = core::loadMesh(dir + "/sphere_bin.ply");
    expectSameGeometry(ascii.mesh, binary.mesh, 0.0);
  }
  void plyBigEndianWithNormalsAndUv() {
    // A binary big-endian PLY with float coordinates, normals and uv, written by hand.
    const core::Mesh tet = core::makeTetrahedron();
    std::string body;
    auto be32 = [&](std::uint32_t v) {
      for (int s = 24; s >= 0; s -= 8) body += static_cast<char>((v >> s) & 0xff);
    };
    auto bef = [&](float f) {
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      be32(u);
    };
    for (int i = 0; i < 4; ++i) {
      for (int c = 0; c < 3; ++c) bef(static_cast<float>(tet.V(i, c)));
      for (int c = 0; c < 3; ++c) bef(static_cast<float>(tet.V(i, c)));
      bef(0.25f * i);
      bef(0.5f);
    }
    for (int f = 0; f < 4; ++f) {
      body += static_cast<char>(3);
      for (int c = 0; c < 3; ++c) be32(static_cast<std::uint32_t>(tet.F(f, c)));
    }
    const std::string dir = test::makeTempDir("io-plybe");
    writeText(dir + "/tet.ply",
              "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
              "property float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\n"
              "element face 4\nproperty list uchar int vertex_indices\nend_header\n" + body);
    const auto r = core::loadMesh(dir + "/tet.ply");
    expectSameGeometry(tet, r.mesh, 1e-6);
    QVERIFY(r.mesh.hasNormals());
    QVERIFY(r.mesh.hasUV());
    QCOMPARE(r.mesh.UV(3, 0), 0.75);
  }
  void stlSample() {
    const auto r = core::loadMesh(test::samplePath("sphere.stl"));
    QCOMPARE(r.mesh.faceCount(), 320);
    // STL stores separate triangles: welding by position must give back the closed sphere.
    const auto report = core::validateMesh(r.mesh);
    QVERIFY(report.genus0);
    QCOMPARE(r.mesh.vertexCount(), 162);
  }
  void objWithMtlAndTexture() {
    const std::string dir = test::makeTempDir("io-obj");
    QImage img(4, 4, QImage::Format_RGB32);
    img.fill(Qt::red);
    QVERIFY(img.save(QString::fromStdString(dir + "/skin.png")));
    writeText(dir + "/box.mtl", "newmtl skin\nKd 0.5 0.25 1.0\nmap_Kd skin.png\n");
    // A cube with one uv per corner: vertices are split at uv seams and must be rejoined.
    writeText(dir + "/box.obj",
              "mtllib box.mtl\n"
              "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "usemtl skin\n"
              "f 1/1 4/2 3/3 2/4\nf 5/1 6/2 7/3 8/4\nf 1/1 2/2 6/3 5/4\nf 2/1 3/2 7/3 6/4\nf 3/1 4/2 8/3 7/4\nf 4/1 1/2 5/3 8/4\n");
    const auto r = core::loadMesh(dir + "/box.obj");
    QCOMPARE(r.format, std::string("obj"));
    QCOMPARE(r.mesh.faceCount(), 12);
    QCOMPARE(r.mesh.vertexCount(), 8);
    QVERIFY(r.mesh.hasUV());
    QVERIFY(core::validateMesh(r.mesh).genus0);
    QCOMPARE(static_cast<int>(r.mesh.materials.size()) >= 1, true);
    bool found = false;
    for (const auto& m : r.mesh.materials)
      if (m.diffuseTexture.find("skin.png") != std::string::npos) {
        found = true;
        QVERIFY(std::abs(m.diffuse.y() - 0.25) < 1e-6);
      }
    QVERIFY(found);
  }
  void objMissingTextureIsANote() {
    const std::string dir = test::makeTempDir("io-objmiss");
    writeText(dir + "/t.mtl", "newmtl a\nKd 1 1 1\nmap_Kd nothere.png\n");
    writeText(dir + "/t.obj", "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nusemtl a\nf 1/1 3/1 2/1\nf 1/1 2/1 4/1\nf 1/1 4/1 3/1\nf 2/1 3/1 4/1\n");
    const auto r = core::loadMesh(dir + "/t.obj");
    QCOMPARE(r.mesh.faceCount(), 4);
    bool noted = false;
    for (const auto& n : r.notes) noted = noted || n.find("nothere.png") != std::string::npos;
    QVERIFY(noted);
  }
  void threeDs() {
    const std::string dir = test::makeTempDir("io-3ds");
    const core::Mesh ball = core::makeIcosphere(1);
    writeText(dir + "/ball.3ds", make3ds(ball));
    const auto r = core::loadMesh(dir + "/ball.3ds");
    QCOMPARE(r.mesh.faceCount(), ball.faceCount());
    QCOMPARE(r.mesh.vertexCount(), ball.vertexCount());
    QVERIFY(core::validateMesh(r.mesh).closed);
  }
  void vrml2IndexedFaceSet() {
    const std::string dir = test::makeTempDir("io-wrl");
    writeText(dir + "/cube.wrl",
              "#VRML V2.0 utf8\n# a cube\nDEF Box Transform { children [ Shape {\n"
              " appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
              " geometry IndexedFaceSet {\n  coord Coordinate { point [ -1 -1 -1, 1 -1 -1, 1 1 -1, -1 1 -1,\n"
              "   -1 -1 1, 1 -1 1, 1 1 1, -1 1 1 ] }\n"
              "  coordIndex [ 0 3 2 1 -1, 4 5 6 7 -1, 0 1 5 4 -1, 1 2 6 5 -1, 2 3 7 6 -1, 3 0 4 7 -1 ]\n"
              " } } ] }\n");
    const auto r = core::loadMesh(dir + "/cube.wrl");
    QCOMPARE(r.format, std::string("wrl"));
    QCOMPARE(r.mesh.vertexCount(), 8);
    QCOMPARE(r.mesh.faceCount(), 12);
    const auto report = core::validateMesh(r.mesh);
    QVERIFY(report.genus0);
    QVERIFY(report.outward);
  }
  void vrml1Coordinate3() {
    const std::string dir = test::makeTempDir("io-wrl1");
    const core::Mesh tet = core::makeTetrahedron();
    std::string pts, idx;
    for (int i = 0; i < 4; ++i) pts += std::to_string(tet.V(i, 0)) + " " + std::to_string(tet.V(i, 1)) + " " + std::to_string(tet.V(i, 2)) + ",\n";
    for (int f = 0; f < 4; ++f) idx += std::to_string(tet.F(f, 0)) + ", " + std::to_string(tet.F(f, 1)) + ", " + std::to_string(tet.F(f, 2)) + ", -1,\n";
    writeText(dir + "/tet.wrl", "#VRML V1.0 ascii\nSeparator {\n Coordinate3 { point [\n" + pts + "] }\n IndexedFaceSet { coordIndex [\n" + idx + "] }\n}\n");
    const auto r = core::loadMesh(dir + "/tet.wrl");
    expectSameGeometry(tet, r.mesh, 1e-5);
  }
  void gltfAndGlbRoundTrip() {
    const std::string dir = test::makeTempDir("io-gltf");
    core::Mesh m = test::loadSample("hand.off");
    core::saveMesh(m, dir + "/hand.gltf");
    core::saveMesh(m, dir + "/hand.glb");
    for (const char* name : {"/hand.gltf", "/hand.glb"}) {
      const auto r = core::loadMesh(dir + name);
      QCOMPARE(r.mesh.faceCount(), m.faceCount());
      QCOMPARE(r.mesh.vertexCount(), m.vertexCount());
      // glTF stores float32.
      QVERIFY((r.mesh.V - m.V).cwiseAbs().maxCoeff() < 1e-5 * (1 + m.V.cwiseAbs().maxCoeff()));
      QVERIFY(core::validateMesh(r.mesh).genus0);
    }
  }
  // Issue 15 item 3: a textured, normal-mapped model exported as GLB and as glTF carries both images
  // (embedded in the buffer, bit for bit) and its tangents; Assimp reads them back.
  void gltfEmbedsTexturesAndTangents() {
    const std::string dir = test::makeTempDir("io-gltf-textures");
    core::Mesh m = core::makeIcosphere(2);
    m.UV.resize(m.vertexCount(), 2);
    for (int i = 0; i < m.vertexCount(); ++i)
      m.UV.row(i) << 0.5 + std::atan2(m.V(i, 1), m.V(i, 0)) / (2 * M_PI), std::acos(std::clamp(m.V(i, 2), -1.0, 1.0)) / M_PI;
    m.N = m.V;
    m = core::withTangents(m);
    QVERIFY(m.hasTangents());
    QImage diffuse(8, 8, QImage::Format_RGB32), normal(8, 8, QImage::Format_RGB32);
    diffuse.fill(QColor(200, 40, 30));
    normal.fill(QColor(128, 128, 255));
    QVERIFY(diffuse.save(QString::fromStdString(dir + "/diffuse.png")));
    QVERIFY(normal.save(QString::fromStdString(dir + "/normal.jpg")));
    core::Material material;
    material.name = "skin";
    material.diffuseTexture = dir + "/diffuse.png";
    material.normalMap = dir + "/normal.jpg";
    m.materials = {material};
    m.faceMaterial = Eigen::VectorXi::Zero(m.faceCount());
    for (const char* name : {"/ball.glb", "/ball.gltf"}) {
      core::saveMesh(m, dir + name);
      Assimp::Importer importer;
      const aiScene* scene = importer.ReadFile(dir + name, 0);
      QVERIFY2(scene, importer.GetErrorString());
      QCOMPARE(scene->mNumTextures, 2u);
      for (const auto& [index, file] : {std::pair{0, "/diffuse.png"}, std::pair{1, "/normal.jpg"}}) {
        QFile f(QString::fromStdString(dir + file));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        const aiTexture* t = scene->mTextures[index];
        QCOMPARE(t->mHeight, 0u);  // compressed: the file as it was
        QCOMPARE(static_cast<qsizetype>(t->mWidth), bytes.size());
        QVERIFY(std::memcmp(t->pcData, bytes.constData(), static_cast<std::size_t>(bytes.size())) == 0);
      }
      QCOMPARE(scene->mNumMeshes, 1u);
      const aiMaterial* used = scene->mMaterials[scene->mMeshes[0]->mMaterialIndex];
      aiString path;
      QCOMPARE(used->GetTexture(aiTextureType_DIFFUSE, 0, &path), AI_SUCCESS);
      QCOMPARE(std::string(path.C_Str()), std::string("*0"));
      QCOMPARE(used->GetTexture(aiTextureType_NORMALS, 0, &path), AI_SUCCESS);
      QCOMPARE(std::string(path.C_Str()), std::string("*1"));
      QVERIFY(scene->mMeshes[0]->mTangents != nullptr);
    }
  }
  void objAndOffRoundTripExactly() {
    const std::string dir = test::makeTempDir("io-rt");
    core::Mesh m = test::loadSample("triceratops.off");
    for (const char* name : {"/t.obj", "/t.off", "/t.ply"}) {
      core::saveMesh(m, dir + name);
      expectSameGeometry(m, core::loadMesh(dir + name).mesh, 0.0);
    }
  }
  // Headers promising absurd counts are rejected before anything is allocated, and indices whose
  // conversion to an integer would be undefined (NaN, 1e300, 2.5) are named errors (found while
  // preparing the fuzz targets).
  void absurdCountsAndIndicesAreNamedErrors() {
    const std::string dir = test::makeTempDir("io-hostile");
    auto message = [&](const std::string& name, const std::string& text) -> std::string {
      writeText(dir + "/" + name, text);
      try {
        core::loadMesh(dir + "/" + name);
      } catch (const core::Error& e) {
        return e.status() == core::Status::BadInput ? e.what() : "wrong status";
      }
      return "accepted";
    };
    const std::string plyHead = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\n";
    const std::string tri = "end_header\n0 0 0\n1 0 0\n0 1 0\n";
    const std::string wrl = "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, "
                            "0 1 0 ] } coordIndex [ 0 1 ";
    const std::pair<std::string, std::string> cases[] = {
        {message("count_overflow.off", "OFF\n1 9223372036854775807 0\n0 0 0\n"), "truncated in the face list"},
        {message("face_size_overflow.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n"),
         "lists fewer vertex indices than its count"},
        {message("billion_vertices.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\n"
                                         "property float y\nproperty float z\nend_header\n0 0 0\n"),
         "header promises 1000000000 vertex records"},
        {message("nan_index.ply", plyHead + "property list uchar float vertex_indices\n" + tri + "3 0 nan 1e300\n"),
         "a vertex index in the face data is not an integer"},
        {message("nan_list_length.ply", plyHead + "property list float int vertex_indices\n" + tri + "nan 0 1 2\n"),
         "a list in the face data has an invalid length"},
        {message("huge_index.wrl", wrl + "1e300 -1 ] } }\n"), "a value in a coordIndex list is not an integer index"},
        {message("fractional_index.wrl", wrl + "2.5 -1 ] } }\n"), "a value in a coordIndex list is not an integer index"},
        {message("nan_coordinate.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
         "vertex 1 has a NaN or infinite coordinate"},
        {message("huge_coordinate.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -2.5e300 0\n3 0 1 2\n"),
         "coordinates reach 2.5e+300; values beyond 1e12"},
    };
    for (const auto& [got, expected] : cases) QVERIFY2(got.find(expected) != std::string::npos, got.c_str());

    // An element without properties holds no bytes, however many records it claims.
    const auto junk = core::loadMesh(writeAndPath(dir, "junk.ply",
        "ply\nformat ascii 1.0\nelement junk 1000000000000000000\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n" + tri + "3 0 1 2\n"));
    QCOMPARE(junk.mesh.F.rows(), Eigen::Index(1));
    // VRML 1.0 face sets over one Coordinate3 share its points rather than copying them per set.
    std::string shared = "#VRML V1.0 ascii\nSeparator { Coordinate3 { point [ 1 1 1, 1 -1 -1, -1 1 -1, -1 -1 1 ] }\n";
    for (int i = 0; i < 4; ++i) shared += " IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] }\n";
    const auto s = core::loadMesh(writeAndPath(dir, "shared.wrl", shared + " IndexedFaceSet { }\n}\n"));
    QCOMPARE(s.mesh.V.rows(), Eigen::Index(4));
    QCOMPARE(s.mesh.F.rows(), Eigen::Index(4));
  }
  void saveIsAtomicAndReportsFailure() {
    const core::Mesh m = core::makeOctahedron();
    QVERIFY_THROWS_EXCEPTION(core::Error, core::saveMesh(m, "/nonexistent-folder/x.obj"));
    QVERIFY_THROWS_EXCEPTION(core::Error, core::saveMesh(m, test::makeTempDir("io-ext") + "/x.xyz"));
    const std::string dir = test::makeTempDir("io-atomic");
    core::saveMesh(m, dir + "/o.ply");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    QCOMPARE(files, 1);  // no temporary left behind
  }
  // The OBJ text goes to the file as it is written (a megabyte at a time, not the whole text in
  // memory first). Cancelled part-way, after several megabytes went out, the old file stays as it
  // was, with no temporary and no new .mtl beside it; uncancelled it reads back exactly.
  void streamedObjIsAtomicWhenCancelled() {
    struct CancelAtPoll : core::Progress {
      explicit CancelAtPoll(int at) : at_(at) {}
      [[nodiscard]] bool cancelled() const override { return ++polls_ >= at_; }
      int at_;
      mutable int polls_ = 0;
    };
    core::Mesh m = core::makeIcosphere(6);  // 81,920 faces: about 4 MB of text
    m.N = m.V;
    core::Material skin;
    skin.name = "skin";
    m.materials = {skin};
    m.faceMaterial = Eigen::VectorXi::Zero(m.faceCount());
    const std::string dir = test::makeTempDir("io-obj-cancel");
    writeText(dir + "/m.obj", "old\n");
    CancelAtPoll late(40);  // in the faces, after the vertices and normals went out
    QVERIFY_THROWS_EXCEPTION(core::Error, core::saveMesh(m, dir + "/m.obj", late));
    QCOMPARE(late.polls_, 40);
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    QCOMPARE(names, std::vector<std::string>{"m.obj"});
    std::ifstream old(dir + "/m.obj");
    std::string line;
    QVERIFY(std::getline(old, line));
    QCOMPARE(line, std::string("old"));
    core::saveMesh(m, dir + "/m.obj");
    QVERIFY(std::filesystem::file_size(dir + "/m.obj") > (std::uintmax_t{3} << 20));
    QVERIFY(std::filesystem::exists(dir + "/m.mtl"));
    expectSameGeometry(m, core::loadMesh(dir + "/m.obj").mesh, 0.0);
  }
};

QTEST_GUILESS_MAIN(TestMeshIo)
#include "test_mesh_io.moc"
