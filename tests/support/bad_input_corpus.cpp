#include "bad_input_corpus.h"

#include "core/io/save_mesh.h"
#include "core/mesh/primitives.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace spheremorph::test {

namespace {

void write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// OFF text for the given vertices and triangles.
std::string off(const std::vector<std::string>& verts, const std::vector<std::string>& faces, int nv = -1, int nf = -1) {
  std::ostringstream s;
  s << "OFF\n" << (nv < 0 ? verts.size() : static_cast<std::size_t>(nv)) << " "
    << (nf < 0 ? faces.size() : static_cast<std::size_t>(nf)) << " 0\n";
  for (const auto& v : verts) s << v << "\n";
  for (const auto& f : faces) s << f << "\n";
  return s.str();
}

std::string offOf(const core::Mesh& m) {
  std::vector<std::string> v, f;
  for (int i = 0; i < m.vertexCount(); ++i) {
    std::ostringstream s;
    s.precision(17);
    s << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2);
    v.push_back(s.str());
  }
  for (int i = 0; i < m.faceCount(); ++i)
    f.push_back("3 " + std::to_string(m.F(i, 0)) + " " + std::to_string(m.F(i, 1)) + " " + std::to_string(m.F(i, 2)));
  return off(v, f);
}

const std::vector<std::string> kTetV = {"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1"};
const std::vector<std::string> kTetF = {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2"};

} // namespace

std::vector<BadInputCase> writeBadInputCorpus(const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  std::vector<BadInputCase> cases;
  auto add = [&](const std::string& name, const std::string& ext, const std::string& bytes, int code,
                 const std::string& expect, std::vector<std::string> args = {}) {
    const std::string path = dir + "/" + name + "." + ext;
    write(path, bytes);
    cases.push_back({name, path, std::move(args), code, expect, false});
  };
  auto tetWith = [&](std::vector<std::string> v, std::vector<std::string> f) { return off(std::move(v), std::move(f)); };

  // --- unreadable or malformed files: named error, exit 2 ---
  add("empty", "off", "", 2, "the file is empty");
  add("header_only", "off", "OFF\n", 2, "ends after its header");
  add("truncated_vertices", "off", off({"0 0 0", "1 0 0"}, {}, 4, 4), 2, "truncated in the vertex list");
  add("truncated_faces", "off", off(kTetV, {"3 0 1 2", "3 0 3 1"}, 4, 4), 2, "truncated in the face list");
  add("wrong_counts", "off", off(kTetV, kTetF, 4, 2), 2, "the surface is open");
  add("index_out_of_range", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 99"}), 2,
      "refers to vertex 99 but the file has only 4 vertices");
  add("negative_index", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 -3 2"}), 2, "refers to vertex -3");
  add("nan_coordinate", "off", tetWith({"1 1 1", "nan -1 -1", "-1 1 -1", "-1 -1 1"}, kTetF), 2, "NaN or infinite");
  add("inf_coordinate", "off", tetWith({"1 1 1", "1 inf -1", "-1 1 -1", "-1 -1 1"}, kTetF), 2, "NaN or infinite");
  add("huge_coordinate", "off", tetWith({"1e300 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1"}, kTetF), 2, "too large");
  add("not_a_number", "off", tetWith({"1 1 1", "1 x -1", "-1 1 -1", "-1 -1 1"}, kTetF), 2,
      "vertex 1 does not have three numeric coordinates");
  add("binary_garbage", "off", std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00\xff\xfe\x00\x13", 12), 2, "not an OFF file");
  add("garbage_ply", "ply", std::string("\x00\x01\x02garbage", 10), 2, "not a PLY file");
  add("unknown_type", "xyz", "12 34 56\n", 2, "unknown file type");
  {
    // Binary PLY whose body is shorter than its header promises.
    std::string body = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
    body += std::string(20, '\0');
    add("ply_wrong_byte_count", "ply", body, 2, "truncated in the vertex data");
  }
  add("ply_face_out_of_range", "ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
      2, "refers to vertex 7 but the file has only 3 vertices");
  add("vrml_no_geometry", "wrl", "#VRML V2.0 utf8\nTransform { children [ Shape { appearance Appearance { } } ] }\n", 2,
      "contains no IndexedFaceSet geometry");
  add("obj_face_out_of_range", "obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", 2, "line 4: a face refers to vertex 9");
  add("obj_no_vertices", "obj", "# only a comment\ng nothing\n", 2, "contains no vertices");
  add("stl_garbage", "stl", "solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n", 2, "could not be read");
  add("gltf_garbage", "gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": [ ", 2, "could not be read");
  add("3ds_garbage", "3ds", std::string("\x4d\x4d\xff\xff\xff\x7f\x3d\x3d", 8), 2, "could not be read");
  {
    const std::string path = dir + "/a_folder.off";
    fs::create_directories(path);
    cases.push_back({"directory", path, {}, 2, "this is a folder", false});
  }
  {
    const std::string path = dir + "/no_permission.off";
    write(path, off(kTetV, kTetF));
    fs::permissions(path, fs::perms::none);
    cases.push_back({"no_permission", path, {}, 2, "cannot be opened for reading", true});
  }
  add("missing_file_placeholder", "off", "", 2, "does not exist");
  cases.back().path = dir + "/does_not_exist.off";
  fs::remove(dir + "/missing_file_placeholder.off");

  // --- readable but not morphable: named problem, exit 2 ---
  add("all_coincident", "off", tetWith({"0 0 0", "0 0 0", "0 0 0", "0 0 0"}, kTetF), 2, "4 faces are degenerate");
  add("zero_area_face", "off", tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "0 0 0", "1 0 0", "2 0 0"},
                                       {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 4 5 6"}),
      2, "1 face is degenerate");
  add("duplicate_face", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 1 3 2"}), 2, "non-manifold");
  add("face_repeats_vertex", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 0 0 1"}), 2, "1 face is degenerate");
  add("nonmanifold_edge", "off", tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "3 3 3"},
                                         {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 0 1 4"}),
      2, "shared by more than two faces");
  add("nonmanifold_vertex", "off",
      tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "3 3 3", "3 1 1", "1 3 1"},
              {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 0 4 5", "3 0 6 4", "3 0 5 6", "3 4 6 5"}),
      2, "separate fans");
  add("open_surface", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3"}), 2, "the surface is open: 1 hole");
  add("two_components", "off",
      tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "11 1 1", "11 -1 -1", "9 1 -1", "9 -1 1"},
              {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 4 5 6", "3 4 7 5", "3 4 6 7", "3 5 7 6"}),
      2, "2 separate components");
  add("inside_out", "off", tetWith(kTetV, {"3 0 2 1", "3 0 1 3", "3 0 3 2", "3 1 2 3"}), 2, "inside out");
  add("mixed_orientation", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 2 3"}), 2, "not consistently oriented");
  add("genus_1", "off", offOf(core::makeVoxelTorus(1)), 2, "genus 1 (one handle)");
  {
    std::vector<std::array<int, 3>> cells;  // a 7x3 slab with three holes
    for (int x = 0; x < 7; ++x)
      for (int y = 0; y < 3; ++y)
        if (!(y == 1 && (x == 1 || x == 3 || x == 5))) cells.push_back({{x, y, 0}});
    add("genus_3", "off", offOf(core::makeVoxelSurface(cells, 1)), 2, "genus 3 (3 handles)");
  }
  add("three_vertices", "off", off({"0 0 0", "1 0 0", "0 1 0"}, {"3 0 1 2", "3 0 2 1"}), 2, "only 3 vertices");
  add("one_triangle", "off", off({"0 0 0", "1 0 0", "0 1 0"}, {"3 0 1 2"}), 2, "only 3 vertices");
  // An open sheet in one plane: repair would close it flat, so thickness is advised instead.
  add("open_flat_sheet", "off", off({"0 0 0", "1 0 0", "0 1 0", "1 1 0"}, {"3 0 1 2", "3 1 3 2"}), 2, "encloses no volume");

  // --- accepted, with an announced repair or note: exit 0 ---
  add("quad_mesh", "off",
      off({"-1 -1 -1", "-1 1 -1", "1 1 -1", "1 -1 -1", "-1 -1 1", "-1 1 1", "1 1 1", "1 -1 1"},
          {"4 0 1 2 3", "4 4 7 6 5", "4 0 4 5 1", "4 1 5 6 2", "4 2 6 7 3", "4 3 7 4 0"}),
      0, "triangulated 6 polygons");
  add("repair_open", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3"}), 0, "filled 1 hole", {"--repair"});
  add("repair_inside_out", "off", tetWith(kTetV, {"3 0 2 1", "3 0 1 3", "3 0 3 2", "3 1 2 3"}), 0,
      "turned the faces outward", {"--repair"});
  add("repair_mixed_orientation", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 2 3"}), 0,
      "to orient the surface consistently", {"--repair"});
  add("repair_duplicate_face", "off", tetWith(kTetV, {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 1 3 2"}), 0,
      "dropped 1 duplicate face", {"--repair"});
  add("repair_zero_area_face", "off",
      tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "0 0 0", "1 0 0", "2 0 0"},
              {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 4 5 6"}),
      0, "dropped 1 degenerate face", {"--repair"});
  add("repair_split_vertices", "off",
      tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "1 1 1"}, {"3 0 1 2", "3 4 3 1", "3 0 2 3", "3 1 3 2"}), 0,
      "welded 1 coincident vertex", {"--repair"});
  add("repair_two_components", "off",
      tetWith({"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1", "11 1 1", "11 -1 -1", "9 1 -1", "9 -1 1", "10 0 0"},
              {"3 0 1 2", "3 0 3 1", "3 0 2 3", "3 1 3 2", "3 4 5 6", "3 4 7 5", "3 4 6 7", "3 5 7 6"}),
      0, "kept the largest of 2 components", {"--repair", "--keep-largest"});
  add("obj_missing_mtl", "obj", "mtllib gone.mtl\nv 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nusemtl skin\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n",
      0, "material library gone.mtl was not found");
  write(dir + "/notex.mtl", "newmtl skin\nKd 1 0 0\nmap_Kd missing.png\n");
  add("obj_missing_texture", "obj", "mtllib notex.mtl\nv 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nvt 0 0\nusemtl skin\nf 1/1 2/1 3/1\nf 1/1 4/1 2/1\nf 1/1 3/1 4/1\nf 2/1 4/1 3/1\n",
      0, "texture missing.png was not found");
  return cases;
}

} // namespace spheremorph::test
