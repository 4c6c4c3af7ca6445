#include "clothsim/obj_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <vector>
#include <sstream>

#include "clothsim/atomic_file.h"
#include "clothsim/errors.h"
#include "clothsim/obj_sequence.h"

namespace clothsim {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("clothsim_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ObjExport, VertexIIsMassIWithNormalsUvsAndFaces) {
  ClothSpec spec;
  spec.num_width_points = 3;
  spec.num_height_points = 2;
  const ClothModel model = build_cloth_model(spec);
  ClothState state = model.initial_state();
  state.set(4, {0.5, 0.75, 1.0});
  std::istringstream in(cloth_to_obj(model, state));
  std::string line;
  std::vector<Vec3> v;
  int vn = 0, vt = 0, f = 0;
  std::string first_face;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Vec3 p;
      ls >> p.x() >> p.y() >> p.z();
      v.push_back(p);
    }
    vn += tag == "vn";
    vt += tag == "vt";
    if (tag == "f" && f++ == 0) first_face = line;
  }
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[4], Vec3(0.5, 0.75, 1.0));
  EXPECT_EQ(v[2], Vec3(1, 1, 0));
  EXPECT_EQ(vn, 6);
  EXPECT_EQ(vt, 6);
  EXPECT_EQ(f, 4);
  EXPECT_EQ(first_face, "f 1/1/1 4/4/4 2/2/2");  // (0,0), (0,1), (1,0), 1-based
}

TEST(ObjExport, WritesThroughATemporaryAndLeavesNoneBehind) {
  const auto dir = fresh_dir("obj");
  prepare_output_directory(dir, false);
  ClothSpec spec;
  spec.num_width_points = spec.num_height_points = 2;
  const ClothModel model = build_cloth_model(spec);
  write_obj(obj_frame_path(dir, 7), model, model.initial_state());
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_000007.obj"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frame_000007.obj.tmp"));
  // a non-empty directory needs force
  EXPECT_THROW(prepare_output_directory(dir, false), ExportError);
  EXPECT_NO_THROW(prepare_output_directory(dir, true));
  std::filesystem::remove_all(dir);
}

TEST(ObjExport, UnwritablePathFailsAndKeepsTheEarlierFile) {
  const auto dir = fresh_dir("obj_fail");
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "keep.txt", "earlier");
  // a path under a regular file cannot be created, even by root
  EXPECT_THROW(write_file_atomically(dir / "keep.txt" / "x.obj", "new"), ExportError);
  EXPECT_THROW(prepare_output_directory(dir / "keep.txt" / "sub", false), ExportError);
  std::ifstream in(dir / "keep.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "earlier");
  try {
    write_file_atomically(dir / "keep.txt" / "x.obj", "new");
  } catch (const ExportError& e) {
    EXPECT_NE(std::string(e.what()).find("keep.txt/x.obj: Not a directory"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ObjSequence, WritesFrameZeroThenEveryKthFrameWithTheStateOfThatFrame) {
  const auto dir = fresh_dir("obj_sequence");
  ClothSpec spec;
  spec.num_width_points = spec.num_height_points = 3;
  const ClothModel model = build_cloth_model(spec);
  ClothState state = model.initial_state();
  ObjSequence seq(dir, 3, false, model, state);
  EXPECT_EQ(seq.files_written(), 1);
  std::vector<bool> written;
  for (int frame = 1; frame <= 7; ++frame) {
    state.position[1][0] = -0.1 * frame;  // a mark of the frame in mass 0's y
    written.push_back(seq.after_frame(model, state));
  }
  EXPECT_EQ(written, (std::vector<bool>{false, false, true, false, false, true, false}));
  EXPECT_EQ(seq.frames(), 7);
  EXPECT_EQ(seq.files_written(), 3);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"frame_000000.obj", "frame_000003.obj", "frame_000006.obj"}));
  // each file holds the state of its own frame (mass 0 is the first vertex)
  state.position[1][0] = -0.6;
  std::ifstream in(dir / "frame_000006.obj");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(cloth_to_obj(model, state)), std::string::npos);
  // a second sequence into the same directory needs force; a bad interval is refused
  EXPECT_THROW(ObjSequence(dir, 1, false, model, state), ExportError);
  EXPECT_THROW(ObjSequence(dir, 0, true, model, state), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace clothsim
