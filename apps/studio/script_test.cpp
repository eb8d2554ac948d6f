#include "script.h"

#include <gtest/gtest.h>

#include "lightlab/scene/input_error.h"

namespace lightlab::studio {
namespace {

TEST(StudioScript, SplitsLinesTokensQuotesAndComments) {
  const auto cmds = parseScript(
      "# a comment\n\ndemo lights\nset lights[0].diffuse 1 0 0 1  # red\n"
      "preset front \"polished gold\"\r\n  quit",
      "s.txt");
  ASSERT_EQ(cmds.size(), 4u);
  EXPECT_EQ(cmds[0].line, 3);
  EXPECT_EQ(cmds[0].tokens, (std::vector<std::string>{"demo", "lights"}));
  EXPECT_EQ(cmds[1].tokens.size(), 6u);
  EXPECT_EQ(cmds[2].tokens, (std::vector<std::string>{"preset", "front", "polished gold"}));
  EXPECT_EQ(cmds[3].line, 6);
  EXPECT_EQ(cmds[3].tokens, (std::vector<std::string>{"quit"}));
}

TEST(StudioScript, UnterminatedQuoteIsAnErrorAtItsPosition) {
  try {
    parseScript("demo lights\nsave-scene \"a b.json\n", "s.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.txt:2:12: unterminated quote (expected a closing \")");
  }
}

TEST(StudioScript, HelpListsEveryCommand) {
  const std::string help = scriptHelp();
  for (const char* c :
       {"demo",   "renderer",   "difference", "set",          "preset",       "shape",   "model",
        "orbit",  "space",      "eye-angle",  "object-angle", "tessellation", "overlay", "scanline",
        "show",   "light",      "optics",
        "frames", "screenshot", "save-scene", "save-code",    "print",        "reset",   "quit"}) {
    EXPECT_NE(help.find(std::string("\n  ") + c + " "), std::string::npos) << c;
  }
}

TEST(StudioScript, HelpGivesTheViewArgumentTheCommandsTake) {
  const std::string help = scriptHelp();
  for (const char* usage :
       {"screenshot view|window FILE [N] ", "save-scene FILE [N] ", "save-code FILE [N] "}) {
    EXPECT_NE(help.find(std::string("\n  ") + usage), std::string::npos) << usage;
  }
}

}  // namespace
}  // namespace lightlab::studio

namespace lightlab::studio {
namespace {

TEST(StudioScript, NumbersAreCheckedWithTheCommandNamed) {
  EXPECT_EQ(scriptNumber("orbit", "-12.5"), -12.5f);
  EXPECT_EQ(scriptInteger("frames", "3"), 3);
  try {
    scriptNumber("orbit", "4x");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "orbit: \"4x\" is not a number");
  }
  EXPECT_THROW(scriptNumber("orbit", "inf"), std::invalid_argument);
  try {
    scriptInteger("tessellation", "2.5");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "tessellation: \"2.5\" is not an integer");
  }
}

}  // namespace
}  // namespace lightlab::studio
