#include "lightlab/raster/texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "lightlab/lighting/simd.h"

namespace lightlab::raster {
namespace {

// A 2×2 texture: black, red / green, white (bottom row first).
Texture quad(TextureFilter filter, TextureWrap wrap) {
  Texture t;
  t.width = t.height = 2;
  t.texels = {{0, 0, 0, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}, {255, 255, 255, 255}};
  t.filter = filter;
  t.wrapS = t.wrapT = wrap;
  return t;
}

TEST(Texture, NearestPicksTheTexelContainingThePoint) {
  const Texture t = quad(TextureFilter::Nearest, TextureWrap::Repeat);
  EXPECT_EQ(sampleTexture(t, {0.25f, 0.25f}), glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(sampleTexture(t, {0.75f, 0.25f}), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(sampleTexture(t, {0.25f, 0.75f}), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(sampleTexture(t, {1.75f, -0.25f}), glm::vec4(1, 1, 1, 1)) << "repeat wraps";
}

TEST(Texture, BilinearBlendsTheFourNearestTexels) {
  const Texture t = quad(TextureFilter::Linear, TextureWrap::ClampToEdge);
  // Equal weights (128/256) in 8-bit fixed point: (0·128 + 255·128 + 128) >> 8 = 128 for red
  // in each row, then 128 between the rows; blue is 255 only at the top right: 64, then 32.
  const glm::vec4 centre = sampleTexture(t, {0.5f, 0.5f});
  EXPECT_FLOAT_EQ(centre.r, 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(centre.g, 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(centre.b, 64.0f / 255.0f);
  EXPECT_EQ(sampleTexture(t, {0.25f, 0.25f}), glm::vec4(0, 0, 0, 1)) << "texel centre";
  EXPECT_EQ(sampleTexture(t, {0.0f, 0.0f}), glm::vec4(0, 0, 0, 1)) << "clamped to the edge";
  const Texture r = quad(TextureFilter::Linear, TextureWrap::Repeat);
  EXPECT_FLOAT_EQ(sampleTexture(r, {0.0f, 0.25f}).r, 128.0f / 255.0f)
      << "repeat blends across the seam";
}

TEST(Texture, NonFiniteCoordinatesAreDefined) {
  const Texture t = quad(TextureFilter::Linear, TextureWrap::Repeat);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec4 c = sampleTexture(t, {nan, 1e30f});
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(std::isnan(c[i]));
}

// GL 2.1 §3.8.8: nearest takes texel ⌊u⌋ of u = frac(s)·width under repeat. Just below an
// integer, at −0 and near ±2²³ (where floats are whole), the texel is the one std::floor names.
TEST(Texture, NearestTakesTheFloorsTexelAtEveryBoundary) {
  Texture t;
  t.width = 8;
  t.height = 1;
  for (int i = 0; i < 8; ++i) t.texels.push_back({std::uint8_t(i), 0, 0, 255});
  t.filter = TextureFilter::Nearest;
  const float below = std::nextafter(1.0f, 0.0f);
  const float coordinates[] = {-0.0f,
                               0.0f,
                               -1e-7f,
                               1e-7f,
                               below,
                               -below,
                               0.125f,
                               -0.125f,
                               0.9375f,
                               -0.9375f,
                               3.5625f,
                               -3.5625f,
                               8388607.5f,
                               -8388607.5f,
                               8388608.0f,
                               -8388609.0f,
                               1e9f,
                               -1e9f,
                               std::nextafter(0.125f, 0.0f),
                               std::nextafter(-0.125f, 0.0f)};
  for (const TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::ClampToEdge}) {
    t.wrapS = t.wrapT = wrap;
    for (const float s : coordinates) {
      float c = s;
      if (wrap == TextureWrap::Repeat) c -= std::floor(c);
      const float u = std::clamp(c, -1.0f, 2.0f) * 8.0f;
      int i = int(std::floor(u));
      i = wrap == TextureWrap::Repeat ? ((i % 8) + 8) % 8 : std::clamp(i, 0, 7);
      EXPECT_EQ(sampleTexture(t, {s, 0.5f}).r, float(i) / 255.0f) << "s = " << s;
    }
  }
}

// textureInPlace (the ray tracer's: a group's hits at once, with its own loop for the 8-bit
// GL_NEAREST path under MODULATE and REPLACE) gives each colour the value of
// applyTexEnv(mode, colour, sampleTexture(texture, st)), bit for bit: every mode, both filters,
// each pair of wraps, the float path, coordinates on and off the texels' edges, outside [0, 1],
// huge and non-finite, and an index list that skips and repeats nothing in order.
TEST(Texture, InPlaceIsTheSampleThenTheEnvironmentBitForBit) {
  Texture t;
  t.width = 5;
  t.height = 3;
  for (int i = 0; i < t.width * t.height; ++i) {
    t.texels.push_back({std::uint8_t(17 * i), std::uint8_t(255 - 13 * i), std::uint8_t(7 * i + 1),
                        std::uint8_t(200 - 9 * i)});
  }
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<glm::vec2> st;
  const float edges[] = {0.0f, -0.0f,  0.2f,          0.2f - 1e-7f, 0.4f,     0.5f,  1.0f,
                         1.3f, -0.35f, -2.0f,         7.99f,        1e6f,     -1e9f, 3e38f,
                         inf,  -inf,   std::nanf(""), 0.6666667f,   0.999999f};
  for (const float s : edges) {
    for (const float r : edges) st.push_back({s, r});
  }
  const std::size_t n = st.size();
  std::vector<std::uint32_t> index(n);
  for (std::size_t i = 0; i < n; ++i)
    index[i] = std::uint32_t((i * 7) % n);  // 7 ∤ n: a permutation
  ASSERT_NE(n % 7, 0u);
  std::vector<glm::vec4> before(n);
  for (std::size_t i = 0; i < n; ++i) {
    before[i] = {0.1f + 0.003f * float(i % 97), 0.9f - 0.002f * float(i % 89), 0.5f, 0.75f};
  }
  const TexEnvMode modes[] = {TexEnvMode::Modulate, TexEnvMode::Replace, TexEnvMode::Decal,
                              TexEnvMode::Blend, TexEnvMode::Add};
  const TextureWrap wraps[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::Clamp};
  int cases = 0;
  for (const TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Linear}) {
    for (const TextureWrap ws : wraps) {
      for (const TextureWrap wt : wraps) {
        for (const bool floatPath : {false, true}) {
          for (const TexEnvMode mode : modes) {
            t.filter = filter, t.wrapS = ws, t.wrapT = wt, t.floatPath = floatPath;
            std::vector<glm::vec4> got = before;
            textureInPlace(t, mode, st.data(), got.data(), index.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
              const glm::vec4 want = applyTexEnv(mode, before[i], sampleTexture(t, st[i]));
              ASSERT_EQ(std::memcmp(&got[i], &want, sizeof want), 0)
                  << "case " << cases << " st (" << st[i].x << ", " << st[i].y << ") got ("
                  << got[i].r << ", " << got[i].g << ", " << got[i].b << ", " << got[i].a
                  << ") want (" << want.r << ", " << want.g << ", " << want.b << ", " << want.a
                  << ")";
            }
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 3 * 3 * 2 * 5);
}

// textureLanes (the per-pixel loops' textured batches in SIMD lanes) gives each fragment the
// value of applyTexEnv(mode, format, colour, sampleTexture(texture, st)), bit for bit, on every
// SIMD target: both filters, each pair of the fixed-point path's wraps, MODULATE, REPLACE and
// DECAL, every base format, textures of one texel and of odd sizes, coordinates on and off the
// texels' edges, outside [0, 1], huge and non-finite, and a count that is no multiple of a vector
// (the last vector's lanes past it are neither read nor written: the planes end there).
TEST(Texture, LanesAreTheSampleThenTheEnvironmentBitForBitOnEveryTarget) {
  std::vector<Texture> textures(3);
  const int sizes[3][2] = {{5, 3}, {1, 1}, {8, 7}};
  for (std::size_t k = 0; k < textures.size(); ++k) {
    Texture& t = textures[k];
    t.width = sizes[k][0];
    t.height = sizes[k][1];
    for (int i = 0; i < t.width * t.height; ++i) {
      t.texels.push_back({std::uint8_t(17 * i + 3), std::uint8_t(255 - 13 * i),
                          std::uint8_t(7 * i + 1), std::uint8_t(200 - 9 * i)});
    }
  }
  const float inf = std::numeric_limits<float>::infinity();
  const float edges[] = {0.0f, -0.0f,  0.2f,          0.2f - 1e-7f, 0.4f,      0.5f,   1.0f,
                         1.3f, -0.35f, -2.0f,         7.99f,        1e6f,      -1e9f,  3e38f,
                         inf,  -inf,   std::nanf(""), 0.6666667f,   0.999999f, -1e-9f, 0.0625f};
  std::vector<float> s, r;
  for (const float a : edges) {
    for (const float b : edges) s.push_back(a), r.push_back(b);
  }
  for (int i = 0; i < 200; ++i) {  // the texels' edges and centres of the sizes above, ±
    s.push_back(float(i) / 40.0f - 1.3f);
    r.push_back(float(i % 17) / 14.0f - 0.2f);
  }
  const std::size_t n = s.size();
  ASSERT_NE(n % 16, 0u);
  std::vector<float> before[4];
  for (std::size_t i = 0; i < n; ++i) {
    before[0].push_back(0.1f + 0.003f * float(i % 97));
    before[1].push_back(0.9f - 0.002f * float(i % 89));
    before[2].push_back(0.5f);
    before[3].push_back(0.25f + 0.001f * float(i % 83));
  }
  const TextureFormat formats[] = {
      TextureFormat::Alpha,     TextureFormat::Luminance, TextureFormat::LuminanceAlpha,
      TextureFormat::Intensity, TextureFormat::Rgb,       TextureFormat::Rgba};
  const TextureWrap wraps[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge};
  const std::vector<std::int64_t> targets = simd::targets();
  ASSERT_FALSE(targets.empty());
  int cases = 0;
  for (const std::int64_t target : targets) {
    const simd::ForceTarget force(target);
    for (Texture& t : textures) {
      for (const TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Linear}) {
        for (const TextureWrap ws : wraps) {
          for (const TextureWrap wt : wraps) {
            for (const TextureFormat format : formats) {
              for (const TexEnvMode mode :
                   {TexEnvMode::Modulate, TexEnvMode::Replace, TexEnvMode::Decal}) {
                t.filter = filter, t.wrapS = ws, t.wrapT = wt, t.format = format;
                ASSERT_TRUE(texturesInLanes(t, mode));
                std::vector<float> got[4] = {before[0], before[1], before[2], before[3]};
                float* const planes[4] = {got[0].data(), got[1].data(), got[2].data(),
                                          got[3].data()};
                textureLanes(t, mode, s.data(), r.data(), planes, n);
                for (std::size_t i = 0; i < n; ++i) {
                  const glm::vec4 cf(before[0][i], before[1][i], before[2][i], before[3][i]);
                  const glm::vec4 want =
                      applyTexEnv(mode, format, cf, sampleTexture(t, {s[i], r[i]}), glm::vec4(0));
                  const glm::vec4 have(got[0][i], got[1][i], got[2][i], got[3][i]);
                  ASSERT_EQ(std::memcmp(&have, &want, sizeof want), 0)
                      << simd::targetName(target) << " case " << cases << " " << t.width << "x"
                      << t.height << " st (" << s[i] << ", " << r[i] << ") got (" << have.r << ", "
                      << have.g << ", " << have.b << ", " << have.a << ") want (" << want.r << ", "
                      << want.g << ", " << want.b << ", " << want.a << ")";
                }
                ++cases;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, int(targets.size()) * 3 * 2 * 2 * 2 * 6 * 3);
  // What it does not take: GL_CLAMP, the float path, a level of detail, BLEND and ADD.
  Texture t = textures[0];
  EXPECT_FALSE(texturesInLanes(t, TexEnvMode::Blend));
  EXPECT_FALSE(texturesInLanes(t, TexEnvMode::Add));
  t.wrapT = TextureWrap::Clamp;
  EXPECT_FALSE(texturesInLanes(t, TexEnvMode::Modulate));
  t = textures[0];
  t.floatPath = true;
  EXPECT_FALSE(texturesInLanes(t, TexEnvMode::Modulate));
  t = textures[0];
  t.mipmap = MipmapFilter::Nearest;
  EXPECT_FALSE(texturesInLanes(t, TexEnvMode::Modulate));
}

TEST(Texture, EnvironmentModes) {
  const glm::vec4 cf(0.5f, 0.5f, 1.0f, 0.8f), ct(1.0f, 0.0f, 0.5f, 0.25f);
  EXPECT_EQ(applyTexEnv(TexEnvMode::Modulate, cf, ct), glm::vec4(0.5f, 0.0f, 0.5f, 0.2f));
  EXPECT_EQ(applyTexEnv(TexEnvMode::Replace, cf, ct), ct);
  const glm::vec4 d = applyTexEnv(TexEnvMode::Decal, cf, ct);
  EXPECT_FLOAT_EQ(d.r, 0.5f * 0.75f + 1.0f * 0.25f);
  EXPECT_FLOAT_EQ(d.b, 1.0f * 0.75f + 0.5f * 0.25f);
  EXPECT_FLOAT_EQ(d.a, 0.8f) << "decal keeps the fragment's alpha";
}

TEST(Texture, CheckerAndImageLayout) {
  const Texture c = checkerTexture(4, 2, {255, 255, 255, 255}, {0, 0, 0, 255});
  EXPECT_EQ(c.texels[0], glm::u8vec4(255, 255, 255, 255));
  EXPECT_EQ(c.texels[2], glm::u8vec4(0, 0, 0, 255));
  EXPECT_EQ(c.texels[2 * 4], glm::u8vec4(0, 0, 0, 255));
  EXPECT_THROW(checkerTexture(4, 5, {}, {}), std::invalid_argument);
  Image img(2, 2);
  img.at(0, 0) = {9, 9, 9, 255};  // top-left of the picture
  const Texture t = textureFromImage(img);
  EXPECT_EQ(t.texels[2], glm::u8vec4(9, 9, 9, 255)) << "the top row is t = 1";
}

TEST(Texture, ClampBlendsTheBorderColourAtTheEdges) {
  // GL_CLAMP, linear: at s = 0 the sample is half the edge texel, half the border (the float
  // path: exact weights); at a texel centre the texel alone; CLAMP_TO_EDGE never the border.
  Texture t = quad(TextureFilter::Linear, TextureWrap::Clamp);
  t.border = {0.0f, 0.0f, 1.0f, 1.0f};
  const glm::vec4 corner = sampleTexture(t, {0.0f, 0.0f});  // black texel, blue border
  EXPECT_FLOAT_EQ(corner.b, 0.75f) << "three of the four taps are the border";
  EXPECT_FLOAT_EQ(corner.r, 0.0f);
  EXPECT_EQ(sampleTexture(t, {0.25f, 0.25f}), glm::vec4(0, 0, 0, 1));
  EXPECT_FLOAT_EQ(sampleTexture(t, {1.0f, 0.25f}).b, 0.5f) << "right edge, bottom row";
  EXPECT_FLOAT_EQ(sampleTexture(t, {3.0f, 0.25f}).b, 0.5f) << "clamped to [0, 1] first";
  t.filter = TextureFilter::Nearest;
  EXPECT_EQ(sampleTexture(t, {-0.5f, 1.5f}), glm::vec4(0, 1, 0, 1)) << "nearest: the edge texel";
}

TEST(Texture, LevelOfDetailFollowsTheTexelsPerPixel) {
  // An 8×8 chain: a quad whose coordinates step 2^k texels per pixel samples level k.
  Texture t;
  t.width = t.height = 8;
  t.texels.assign(64, glm::u8vec4(10, 0, 0, 255));
  t.mipmap = MipmapFilter::Nearest;
  t.filter = TextureFilter::Nearest;
  for (int size = 4, k = 1; size >= 1; size /= 2, ++k) {
    t.mipmaps.push_back(
        {size, size,
         std::vector<glm::u8vec4>(std::size_t(size * size),
                                  glm::u8vec4(std::uint8_t(10 * (k + 1)), 0, 0, 255))});
  }
  for (int k = 0; k <= 3; ++k) {
    const float step = float(1 << k) / 8.0f;  // s per pixel: 2^k texels of level 0
    const TextureLod lod = textureLod(t, {step, 0.0f}, {0.0f, step});
    EXPECT_EQ(lod.level0, k) << k;
    EXPECT_EQ(lod.minified, k > 0) << k;
    EXPECT_FLOAT_EQ(sampleTexture(t, {0.3f, 0.3f}, lod, lod.minified).r,
                    float(10 * (k + 1)) / 255.0f);
  }
  EXPECT_EQ(textureLod(t, {100.0f, 0.0f}, {0.0f, 0.0f}).level0, 3) << "clamped to the last";
  // Linear between levels: 1.5 texels per pixel is λ = ½·log2(2.25), with llvmpipe's
  // piecewise-linear log2 ½·(1 + 0.125) = 0.5625 (the exact one: 0.585).
  t.mipmap = MipmapFilter::Linear;
  const TextureLod half = textureLod(t, {1.5f / 8.0f, 0.0f}, {0.0f, 0.0f});
  EXPECT_EQ(half.level0, 0);
  EXPECT_EQ(half.level1, 1);
  EXPECT_FLOAT_EQ(half.fraction, 0.5625f);
}

TEST(Texture, EnvironmentsByBaseFormat) {
  const glm::vec4 cf(0.5f, 0.25f, 1.0f, 0.5f), ct(0.2f, 0.4f, 0.6f, 0.8f), cc(1, 0, 0, 1);
  // Luminance under REPLACE keeps the fragment's alpha; alpha textures keep its colour.
  EXPECT_EQ(applyTexEnv(TexEnvMode::Replace, TextureFormat::Luminance, cf, ct, cc),
            glm::vec4(0.2f, 0.4f, 0.6f, 0.5f));
  EXPECT_EQ(applyTexEnv(TexEnvMode::Replace, TextureFormat::Alpha, cf, ct, cc),
            glm::vec4(0.5f, 0.25f, 1.0f, 0.8f));
  // BLEND: Cf(1 − Ct) + Cc·Ct; ADD clamps at 1.
  const glm::vec4 blend = applyTexEnv(TexEnvMode::Blend, TextureFormat::Rgb, cf, ct, cc);
  EXPECT_FLOAT_EQ(blend.r, 0.5f * 0.8f + 0.2f);
  EXPECT_FLOAT_EQ(blend.g, 0.25f * 0.6f);
  EXPECT_FLOAT_EQ(blend.a, 0.5f);
  const glm::vec4 add = applyTexEnv(TexEnvMode::Add, TextureFormat::Rgba, cf, ct, cc);
  EXPECT_FLOAT_EQ(add.b, 1.0f);
  EXPECT_FLOAT_EQ(add.a, 0.4f);
  EXPECT_EQ(applyTexEnv(TexEnvMode::Decal, TextureFormat::Luminance, cf, ct, cc), cf)
      << "undefined: the fragment's colour, as Mesa";
}

}  // namespace
}  // namespace lightlab::raster
