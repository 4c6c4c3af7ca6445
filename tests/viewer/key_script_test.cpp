// Parsing of --keys scripts without a window.
#include "clothsim_viewer/key_script.h"

#include <gtest/gtest.h>

using namespace clothsim;

TEST(KeyScript, ParsesFramesAndKeysInFrameOrder) {
  const auto keys = parse_key_script("5:P, 6:n,9:R ,2:esc,3:space,4:S,7:1,7:2,7:3");
  const std::vector<ScriptedKey> expected = {
      {2, ViewerAction::quit},           {3, ViewerAction::reset_camera},  {4, ViewerAction::screenshot},
      {5, ViewerAction::toggle_pause},   {6, ViewerAction::step_one_frame}, {7, ViewerAction::mode_wireframe},
      {7, ViewerAction::mode_normals},   {7, ViewerAction::mode_shaded},    {9, ViewerAction::restart}};
  EXPECT_EQ(keys, expected);
}

TEST(KeyScript, SameFramePressesKeepTheirOrder) {
  const auto keys = parse_key_script("3:S,1:P,3:N,3:STATE");
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_EQ(keys[0], (ScriptedKey{1, ViewerAction::toggle_pause}));
  EXPECT_EQ(keys[1], (ScriptedKey{3, ViewerAction::screenshot}));
  EXPECT_EQ(keys[2], (ScriptedKey{3, ViewerAction::step_one_frame}));
  EXPECT_EQ(keys[3], (ScriptedKey{3, ViewerAction::print_state}));
}

TEST(KeyScript, ScriptOnlyNames) {
  const auto keys = parse_key_script("0:STRUCTURAL,0:shearing,0:Bending,0:SELFCOLLISION,0:STATE,0:H,0:PANEL,0:ESCAPE");
  ASSERT_EQ(keys.size(), 8u);
  EXPECT_EQ(keys[0].action, ViewerAction::toggle_structural);
  EXPECT_EQ(keys[1].action, ViewerAction::toggle_shearing);
  EXPECT_EQ(keys[2].action, ViewerAction::toggle_bending);
  EXPECT_EQ(keys[3].action, ViewerAction::toggle_self_collision);
  EXPECT_EQ(keys[4].action, ViewerAction::print_state);
  EXPECT_EQ(keys[5].action, ViewerAction::toggle_panel);
  EXPECT_EQ(keys[6].action, ViewerAction::toggle_panel);
  EXPECT_EQ(keys[7].action, ViewerAction::quit);
}

TEST(KeyScript, EmptyScriptHasNoPresses) {
  EXPECT_TRUE(parse_key_script("").empty());
  EXPECT_TRUE(parse_key_script("   ").empty());
}

TEST(KeyScript, NamesRoundTrip) {
  for (int a = 0; a <= static_cast<int>(ViewerAction::print_view); ++a) {
    const auto action = static_cast<ViewerAction>(a);
    EXPECT_EQ(action_from_name(action_name(action)), action) << action_name(action);
  }
}

TEST(KeyScript, RejectsMalformedItems) {
  for (const char* bad : {"P", "x:P", "-1:P", "3:", "3:Q", "1:P,", "1.5:P", ":P", "1:P,,2:N", "99999999999999999999:P"}) {
    EXPECT_THROW(parse_key_script(bad), KeyScriptError) << bad;
  }
  try {
    parse_key_script("4:P,7:XYZ");
    FAIL();
  } catch (const KeyScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("7:XYZ"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
}

TEST(KeyScript, TakeHandsOutEachFrameOnce) {
  KeyScript script(parse_key_script("0:P,2:N,2:S,5:R"));
  EXPECT_EQ(script.take(0), std::vector<ViewerAction>{ViewerAction::toggle_pause});
  EXPECT_TRUE(script.take(1).empty());
  EXPECT_EQ(script.take(2), (std::vector<ViewerAction>{ViewerAction::step_one_frame, ViewerAction::screenshot}));
  EXPECT_TRUE(script.take(2).empty());
  EXPECT_EQ(script.remaining(), 1u);
  EXPECT_FALSE(script.done());
  EXPECT_EQ(script.take(9), std::vector<ViewerAction>{ViewerAction::restart});
  EXPECT_TRUE(script.done());
}
