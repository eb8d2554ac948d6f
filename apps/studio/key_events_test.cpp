#include "key_events.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <string>

namespace lightlab::studio {
namespace {

// Each frame's delivered events, as "key:action" words.
std::string frame(KeyEvents& keys) {
  std::string s;
  keys.deliver([&](const KeyEvents::Event& e) {
    if (!s.empty()) s.push_back(' ');
    s.append(std::to_string(e.key)).push_back(':');
    s.append(std::to_string(e.action));
  });
  return s;
}

TEST(StudioKeyEvents, APressAndReleaseBetweenTwoFramesAreSeenInTwoFrames) {
  KeyEvents keys;
  keys.push({GLFW_KEY_ESCAPE, 9, GLFW_PRESS, 0});
  keys.push({GLFW_KEY_ESCAPE, 9, GLFW_RELEASE, 0});
  EXPECT_EQ(frame(keys), "256:1");  // down for the whole frame
  EXPECT_EQ(keys.pending(), 1u);
  EXPECT_EQ(frame(keys), "256:0");
  EXPECT_EQ(frame(keys), "");
}

TEST(StudioKeyEvents, DifferentKeysChangeInTheSameFrameAndKeepTheirOrder) {
  KeyEvents keys;
  keys.push({GLFW_KEY_LEFT_CONTROL, 37, GLFW_PRESS, 0});
  keys.push({GLFW_KEY_A, 38, GLFW_PRESS, GLFW_MOD_CONTROL});
  keys.push({GLFW_KEY_A, 38, GLFW_REPEAT, GLFW_MOD_CONTROL});
  keys.push({GLFW_KEY_A, 38, GLFW_RELEASE, GLFW_MOD_CONTROL});
  keys.push({GLFW_KEY_LEFT_CONTROL, 37, GLFW_RELEASE, 0});
  // The release of A waits, and the control key's release after it waits too: ctrl stays held
  // while A is seen down, as it was typed.
  EXPECT_EQ(frame(keys), "341:1 65:1 65:2");
  EXPECT_EQ(frame(keys), "65:0 341:0");
}

TEST(StudioKeyEvents, ATapPerFrameIsDeliveredAtOnce) {
  KeyEvents keys;
  keys.push({GLFW_KEY_F1, 67, GLFW_PRESS, 0});
  EXPECT_EQ(frame(keys), "290:1");
  keys.push({GLFW_KEY_F1, 67, GLFW_RELEASE, 0});
  EXPECT_EQ(frame(keys), "290:0");
}

}  // namespace
}  // namespace lightlab::studio
