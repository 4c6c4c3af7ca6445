// The --mouse script parser.
#include "clothsim_viewer/mouse_script.h"

#include <gtest/gtest.h>

using namespace clothsim;

TEST(MouseScript, ParsesEveryActionSortedByFrame) {
  const auto events =
      parse_mouse_script(" 12:move:600:300.5, 10:grab:512:400 ,30:release, 31:PIN:1:2, 32:orbit:5:6");
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0], (ScriptedMouse{10, MouseAction::grab, 512, 400}));
  EXPECT_EQ(events[1], (ScriptedMouse{12, MouseAction::move, 600, 300.5}));
  EXPECT_EQ(events[2], (ScriptedMouse{30, MouseAction::release, 0, 0}));
  EXPECT_EQ(events[3], (ScriptedMouse{31, MouseAction::pin, 1, 2}));
  EXPECT_EQ(events[4], (ScriptedMouse{32, MouseAction::orbit, 5, 6}));
  EXPECT_TRUE(parse_mouse_script("  ").empty());
}

TEST(MouseScript, BadItemsNameTheItemAndWhatWasExpected) {
  auto error = [](const char* script) {
    try {
      parse_mouse_script(script);
    } catch (const MouseScriptError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("grab"), "--mouse item 'grab': expected FRAME:ACTION:X:Y, e.g. 10:grab:512:400");
  EXPECT_EQ(error("-1:grab:1:2"), "--mouse item '-1:grab:1:2': the frame must be an integer >= 0");
  EXPECT_EQ(error("1:poke:1:2"),
            "--mouse item '1:poke:1:2': unknown action; known actions: grab move release pin orbit");
  EXPECT_EQ(error("1:grab:1"), "--mouse item '1:grab:1': expected FRAME:ACTION:X:Y");
  EXPECT_EQ(error("1:release:1:2"), "--mouse item '1:release:1:2': release takes no position");
  EXPECT_EQ(error("1:move:x:2"), "--mouse item '1:move:x:2': X and Y must be numbers (window pixels)");
}
