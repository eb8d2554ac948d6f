// End-to-end tests: run the real lightlab binary (path from CMake) in tests/cli/data and check
// its exit status, stdout and stderr. Expected colours are worked out by hand from the lighting
// equation (GL 2.1 §2.14.1), not by calling the library.
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_lightlab.h"

namespace {

struct PrintedColor {
  std::array<double, 4> rgba{};
  std::array<int, 4> bits{};
};

// The "final color  primary" line of one side of one point in the text report:
// point = 1, 2, ...; side = "front" or "back".
PrintedColor printedPrimary(const std::string& out, int point, std::string_view side) {
  PrintedColor c;
  std::size_t at = out.find(fmt::format("\npoint {}:", point));
  at = out.find(fmt::format("\n  {} side", side), at);
  at = out.find("final color     primary", at);
  EXPECT_NE(at, std::string::npos) << out;
  if (at == std::string::npos) return c;
  std::istringstream line(out.substr(at + 23, out.find('\n', at) - at - 23));
  std::string eightBit;
  line >> c.rgba[0] >> c.rgba[1] >> c.rgba[2] >> c.rgba[3] >> eightBit >> c.bits[0] >> c.bits[1] >>
      c.bits[2] >> c.bits[3];
  EXPECT_EQ(eightBit, "8-bit");
  return c;
}

void expectColor(const PrintedColor& c, std::array<double, 4> expected) {
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(c.rgba[i], expected[i], 1.5e-6) << "channel " << i;  // printed with 6 decimals
    EXPECT_EQ(c.bits[i], std::lround(expected[i] * 255.0)) << "channel " << i;
  }
}

// The default example's first point faces the viewer (n = (0,0,1)) and only light 0 (white,
// directional, 60° above the view axis) reaches it: n·L = cos 60° = 1/2; the half vector between
// L and the viewer (0,0,1) is 30° from n, so (n·ĥ)^32 = (cos² 30°)^16 = (3/4)^16. With the
// global ambient 0.2 and the front material a = (0.1,0.2,0.4), d = (0.2,0.4,0.8), s = 0.6:
//   c = 0.2·a + 0.5·d + (3/4)^16·s.
std::array<double, 4> defaultPoint1Front() {
  const double spec = std::pow(0.75, 16) * 0.6;
  return {0.2 * 0.1 + 0.5 * 0.2 + spec, 0.2 * 0.2 + 0.5 * 0.4 + spec, 0.2 * 0.4 + 0.5 * 0.8 + spec,
          1.0};
}

TEST(CliShade, DefaultRunPrintsTheHandComputedColor) {
  const Outcome r = lightlab({"shade"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("examples/lighting/default.json (built in)"), std::string::npos);
  expectColor(printedPrimary(r.out, 1, "front"), defaultPoint1Front());
  // Point 4 faces away; two-sided lighting lights its back (−n = (0,0,1)) with the back material
  // ambient = diffuse = (0.8,0.6,0.2), no specular: c = 0.2·m + cos 60°·m = 0.7·m.
  expectColor(printedPrimary(r.out, 4, "back"), {0.56, 0.42, 0.14, 1.0});
}

TEST(CliShade, JsonCarriesTheSameNumbers) {
  const Outcome text = lightlab({"shade"});
  const Outcome r = lightlab({"shade", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["variant"], "opengl");
  EXPECT_EQ(j["specular_dot"], "n_dot_h");
  ASSERT_EQ(j["points"].size(), 4u);
  const nlohmann::json& front = j["points"][0]["front"];
  const std::array<double, 4> expected = defaultPoint1Front();
  const PrintedColor printed = printedPrimary(text.out, 1, "front");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(front["primary"][i].get<double>(), expected[i], 1e-6);
    EXPECT_NEAR(front["primary"][i].get<double>(), printed.rgba[i], 5e-7);
    EXPECT_EQ(front["primary_8bit"][i].get<int>(), printed.bits[i]);
  }
  ASSERT_EQ(front["lights"].size(), 3u);
  EXPECT_EQ(front["lights"][0]["type"], "directional");
  EXPECT_NEAR(front["lights"][0]["n_dot_l"].get<double>(), 0.5, 1e-6);
  EXPECT_EQ(front["lights"][1]["type"], "point");
  EXPECT_EQ(front["lights"][2]["type"], "spot");
  EXPECT_EQ(front["lights"][2]["spot"].get<double>(), 0.0);  // outside the 30° cone
  EXPECT_TRUE(j["points"][3]["back"].is_object());
}

TEST(CliShade, BuiltInDefaultIsTheExampleFile) {
  const Outcome builtIn = lightlab({"shade", "--json"});
  const Outcome file =
      lightlab({"shade", "--json", LIGHTLAB_EXAMPLES_DIR "/lighting/default.json"});
  ASSERT_EQ(file.status, 0) << file.err;
  nlohmann::json a = nlohmann::json::parse(builtIn.out), b = nlohmann::json::parse(file.out);
  a.erase("source");
  b.erase("source");
  EXPECT_EQ(a, b);
}

TEST(CliShade, DirectionalLightAt60DegreesGivesHalfTheDiffuse) {
  const Outcome r = lightlab({"shade", "lambert60.json"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectColor(printedPrimary(r.out, 1, "front"), {0.4, 0.4, 0.4, 1.0});  // 0.8·cos 60°
  EXPECT_NE(r.out.find("two_side is false"), std::string::npos);
}

TEST(CliShade, PointOptionReplacesThePointsAndUsesTheNormalAsGiven) {
  // A normal of length 2 is not normalized: n·L = 2·cos 60° = 1, so the colour is 0.8.
  const Outcome r =
      lightlab({"shade", "lambert60.json", "--point", "-1,2,-3", "--normal", "0,0,2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("point 2"), std::string::npos);
  expectColor(printedPrimary(r.out, 1, "front"), {0.8, 0.8, 0.8, 1.0});
}

TEST(CliShade, ColorOptionFeedsColorMaterial) {
  // Light 0 straight along n: the diffuse term is the vertex colour itself.
  const Outcome r = lightlab(
      {"shade", "color_material.json", "--point=0,0,-1", "--normal=0,0,1", "--color=1,0.5,0,0.25"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectColor(printedPrimary(r.out, 1, "front"), {1.0, 0.5, 0.0, 0.25});
}

// Shadows' factor, taught: light 0 half hidden halves its diffuse term; the ambient stays unless
// asked (lambert60.json: light 0 alone, diffuse 0.8 · cos 60° = 0.4, no ambient anywhere).
TEST(CliShade, VisibilityScalesTheLightsDiffuse) {
  const Outcome r = lightlab({"shade", "lambert60.json", "--visibility", "0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectColor(printedPrimary(r.out, 1, "front"), {0.2, 0.2, 0.2, 1.0});
  EXPECT_NE(r.out.find("shadows: visibility 0.5 of lights 0..0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" vis "), std::string::npos) << r.out;
  const Outcome j = lightlab(
      {"shade", "lambert60.json", "--json", "--visibility=0.25", "--visibility-scales-ambient"});
  ASSERT_EQ(j.status, 0) << j.err;
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["points"][0]["front"]["lights"][0]["visibility"], 0.25);
  EXPECT_NEAR(doc["points"][0]["front"]["primary"][0].get<double>(), 0.1, 1e-6);
  // Without the option nothing changes, and the text has no vis column.
  const Outcome plain = lightlab({"shade", "lambert60.json"});
  EXPECT_EQ(plain.out.find(" vis "), std::string::npos);

  const Outcome bad = lightlab({"shade", "lambert60.json", "--visibility", "1.5"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("expected comma-separated numbers in [0, 1], got \"1.5\""),
            std::string::npos)
      << bad.err;
  std::string many = "1";
  for (int i = 0; i < 8; ++i) many += ",1";
  const Outcome tooMany = lightlab({"shade", "lambert60.json", "--visibility", many});
  EXPECT_EQ(tooMany.status, 2);
  EXPECT_EQ(tooMany.err, "lightlab shade: --visibility: 9 values for 8 lights\n");
  EXPECT_NE(lightlab({"shade", "--visibility-scales-ambient"}).status, 0);
}

TEST(CliShade, TextbookVariant) {
  // Textbook: R = 2(n·L)n − L = (0, −sin 60°, 1/2), R·V = 1/2, (1/2)^32 ≈ 2e-10: no highlight.
  const Outcome r = lightlab({"shade", "--json", "--variant", "textbook"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["variant"], "textbook");
  EXPECT_EQ(j["specular_dot"], "r_dot_v");
  const std::array<double, 3> expected{0.12, 0.24, 0.48};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(j["points"][0]["front"]["primary"][i].get<double>(), expected[i], 1e-6);
  }
}

TEST(CliErrors, OutOfRangeValueNamesFileLineColumnAndRange) {
  const Outcome r = lightlab({"shade", "bad_spot_cutoff.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "lightlab: bad_spot_cutoff.json:6:22: lights[1].spot_cutoff: GL_SPOT_CUTOFF = 95 is "
            "invalid: expected [0, 90] or 180\n");
}

TEST(CliErrors, UnknownKeyGetsASuggestion) {
  const Outcome r = lightlab({"shade", "unknown_key.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "lightlab: unknown_key.json:3:5: unknown key \"difuse\" in material (did you mean "
            "\"diffuse\"?)\n");
}

TEST(CliErrors, MissingFileNamesThePath) {
  const Outcome r = lightlab({"shade", "no_such_file.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lightlab: no_such_file.json: cannot open file: No such file or directory\n");
}

TEST(CliErrors, SyntaxErrorGivesLineAndColumn) {
  const Outcome r = lightlab({"shade", "bad_syntax.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "lightlab: bad_syntax.json:4:3: syntax error while parsing object key - unexpected "
            "'}'; expected string literal\n");
}

TEST(CliUsage, BadUsageExits2) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{},
                                             {"frobnicate"},
                                             {"shade", "--variant", "phong"},
                                             {"shade", "--point", "0,0,-1"},
                                             {"shade", "--point", "0,0", "--normal", "0,0,1"},
                                             {"shade", "--color", "1,0,0"}}) {
    const Outcome r = lightlab(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.err.starts_with("lightlab: ")) << r.err;
  }
}

TEST(CliUsage, HelpAndVersion) {
  const Outcome help = lightlab({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("shade"), std::string::npos);
  const Outcome shadeHelp = lightlab({"shade", "--help"});
  EXPECT_EQ(shadeHelp.status, 0);
  for (const char* option : {"--json", "--variant", "--point", "--normal", "--color"}) {
    EXPECT_NE(shadeHelp.out.find(option), std::string::npos) << option;
  }
  const Outcome version = lightlab({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, "lightlab 0.1.0\n");
}

}  // namespace
