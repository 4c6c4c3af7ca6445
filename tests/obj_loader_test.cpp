// OBJ reading for mesh colliders, and the box, capsule and mesh scene keys.
#include "clothsim/obj_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "test_support.h"

namespace clothsim {
namespace {

// The error's JSON path (or "line N") and message, or "no error".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.json_path() + ": " + e.message();
  }
  return "no error";
}

TEST(ObjLoader, ReadsVerticesAndSplitsPolygonsIntoFans) {
  const TriangleMesh m = parse_obj(
      "# a comment\nmtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "s off\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -4//1 -2//1 -1//1  # relative\n",
      "quad.obj");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[1], Vec3(1, 0, 0));
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangle_line, (std::vector<int>{11, 11, 12}));
}

TEST(ObjLoader, AcceptsWindowsLineEnds) {
  const TriangleMesh m = parse_obj("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "crlf.obj");
  EXPECT_EQ(m.triangles.size(), 1u);
}

TEST(ObjLoader, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 x 0\n", "a.obj"); }),
            "line 2: expected a number for the vertex, got \"x\"");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0\n", "a.obj"); }), "line 2: expected \"v x y z\", got 2 values");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "a.obj"); }),
            "line 4: bad face index 4 (3 vertices defined so far)");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "a.obj"); }),
            "line 4: bad face index 0 (3 vertices defined so far)");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 -5 2\n", "a.obj"); }),
            "line 4: bad face index -5 (3 vertices defined so far)");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n", "a.obj"); }),
            "line 4: expected a vertex index, got \"two\"");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nf 1 2\n", "a.obj"); }),
            "line 3: a face needs at least 3 vertices, got 2");
  EXPECT_EQ(error_of([] { parse_obj("", "a.obj"); }), ": the OBJ file is empty");
  EXPECT_EQ(error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "a.obj"); }),
            ": the OBJ file has no triangles (no \"f\" lines)");
  try {
    parse_obj("v nan 0 0\n", "b.obj");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "b.obj");
    EXPECT_EQ(std::string(e.what()), "b.obj: line 1: expected a number for the vertex, got \"nan\"");
  }
}

TEST(ObjLoader, MissingFileIsASceneError) {
  EXPECT_EQ(error_of([] { load_obj("/nonexistent/dir/x.obj"); }), ": cannot open the OBJ file");
}

// Each would block or read without end if the loader opened it: the error comes at once.
TEST(ObjLoader, RefusesWhatIsNotARegularFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "clothsim_obj_not_regular";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path fifo = dir / "pipe.obj";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of([] { load_obj("/dev/zero"); }),
            ": is not a regular file (a device, FIFO or socket), not an OBJ file");
  EXPECT_EQ(error_of([&] { load_obj(fifo); }),
            ": is not a regular file (a device, FIFO or socket), not an OBJ file");
  EXPECT_EQ(error_of([&] { load_obj(dir); }), ": is a directory, not an OBJ file");
  std::filesystem::remove_all(dir);
}

TEST(ObjLoader, RefusesAFileOverTheSizeLimit) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "clothsim_obj_too_large.obj";
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::filesystem::resize_file(file, max_obj_file_bytes + 1);  // sparse: nothing is written
  EXPECT_EQ(error_of([&] { load_obj(file); }),
            ": is 268435457 bytes, over the 256 MiB limit for an OBJ file");
  std::filesystem::remove(file);
}

TEST(ObjLoader, ShippedTorusIsClosed) {
  const TriangleMesh m = load_obj(test::scene_dir() / "meshes" / "torus.obj");
  EXPECT_EQ(m.vertices.size(), 24u * 12u);
  EXPECT_EQ(m.triangles.size(), 576u);
  EXPECT_NO_THROW(build_mesh_collider(m, Vec3::Zero(), 1.0, 0.0, "torus.obj"));
}

// ---- scene keys ----

constexpr const char* cloth = R"("cloth": {"width": 1, "height": 1, "num_width_points": 2, "num_height_points": 2})";

std::string scene_with(const std::string& body) { return std::string("{") + cloth + ", " + body + "}"; }

TEST(ShapeSceneKeys, BoxCapsuleAndMeshAreRead) {
  const Scene s = load_scene(test::scene_dir() / "mesh.json");
  ASSERT_EQ(s.colliders.meshes.size(), 1u);
  EXPECT_EQ(s.colliders.meshes[0].triangles.size(), 576u);
  EXPECT_DOUBLE_EQ(s.colliders.meshes[0].friction, 0.3);
  const Scene b = parse_scene(
      scene_with(R"("box": [{"center": [1, 2, 3], "half_extents": [0.1, 0.2, 0.3], "rotation_deg": [0, 0, 90],
                            "friction": 0.5}, {"center": [0, 0, 0], "half_extents": [1, 1, 1]}],
                    "capsule": {"a": [0, 0, 0], "b": [0, 0, 0], "radius": 0.5})"),
      "inline");
  ASSERT_EQ(b.colliders.boxes.size(), 2u);
  EXPECT_EQ(b.colliders.boxes[0].center, Vec3(1, 2, 3));
  EXPECT_NEAR((b.colliders.boxes[0].rotation * Vec3(1, 0, 0) - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(b.colliders.boxes[1].rotation, Eigen::Matrix3d::Identity());
  EXPECT_DOUBLE_EQ(b.colliders.boxes[1].friction, 0.0);
  ASSERT_EQ(b.colliders.capsules.size(), 1u);  // a == b: a sphere
  EXPECT_DOUBLE_EQ(b.colliders.capsules[0].radius, 0.5);
}

TEST(ShapeSceneKeys, BadValuesNameTheJsonPath) {
  auto err = [](const std::string& body) { return error_of([&] { parse_scene(scene_with(body), "s.json"); }); };
  EXPECT_EQ(err(R"("box": {"center": [0, 0, 0], "half_extents": [1, 0, 1]})"),
            "box.half_extents[1]: expected a number > 0, got 0");
  EXPECT_EQ(err(R"("box": [{"center": [0, 0, 0], "half_extents": [1, 1, 1], "friction": 1.5}])"),
            "box[0].friction: expected a number in [0, 1], got 1.5");
  EXPECT_EQ(err(R"("box": {"center": [0, 0, 0], "half_extents": [1, 1, 1], "rotation": [0, 0, 0]})"),
            "box.rotation: unknown key (expected one of: center, half_extents, rotation_deg, friction, motion)");
  EXPECT_EQ(err(R"("box": {"half_extents": [1, 1, 1]})"), "box.center: missing required key");
  EXPECT_EQ(err(R"("capsule": {"a": [0, 0, 0], "b": [1, 0, 0], "radius": -1})"),
            "capsule.radius: expected a number > 0, got -1");
  EXPECT_EQ(err(R"("capsule": {"a": [0, 0, 0], "b": [1, 0, 0], "radius": 1, "friction": -0.1})"),
            "capsule.friction: expected a number in [0, 1], got -0.1");
  EXPECT_EQ(err(R"("mesh": {"obj": 3})"), "mesh.obj: expected the path of an OBJ file, got number 3");
  EXPECT_EQ(err(R"("mesh": {"obj": "x.obj", "scale": 0})"), "mesh.scale: expected a number > 0, got 0");
  EXPECT_EQ(err(R"("mesh": {"obj": "no-such-file.obj"})"), "mesh.obj: no-such-file.obj: cannot open the OBJ file");
  EXPECT_EQ(err(R"("mesh": {"obj": "/dev/zero"})"),
            "mesh.obj: /dev/zero: is not a regular file (a device, FIFO or socket), not an OBJ file");
}

TEST(ShapeSceneKeys, ObjErrorsNameSceneFileObjFileAndLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "clothsim_obj_loader_test";
  std::filesystem::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
  std::ofstream(dir / "meshes" / "empty.obj") << "";
  std::ofstream(dir / "scene.json") << scene_with(R"("mesh": [{"obj": "meshes/empty.obj"}, {"obj": "meshes/bad.obj"}])");
  try {
    load_scene(dir / "scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), (dir / "scene.json").string());
    EXPECT_EQ(e.json_path(), "mesh[0].obj");
    EXPECT_EQ(e.message(), (dir / "meshes" / "empty.obj").string() + ": the OBJ file is empty");
  }
  std::ofstream(dir / "scene.json") << scene_with(R"("mesh": {"obj": "meshes/bad.obj", "friction": 0.2})");
  try {
    load_scene(dir / "scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.message(), (dir / "meshes" / "bad.obj").string() + ": line 4: bad face index 9 (3 vertices defined so far)");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace clothsim
