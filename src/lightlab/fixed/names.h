// One names table per fixed-function enum: each value's GLenum and its C spelling (for the GL
// layer, codegen and the Mesa tests), its name in scene files and on the command line, and the
// name printed in captions. In: an enum value, a name or a GLenum. Out: the others, or nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lightlab/fixed/raster_state.h"
#include "lightlab/fixed/shading.h"
#include "lightlab/fixed/shadow.h"
#include "lightlab/fixed/texture.h"
#include "lightlab/lighting/light_model.h"

namespace lightlab {

/// One value of an enum and its names. The GLenum numbers are GL/gl.h's (gl_test checks them
/// against the header, which this module does not include).
template <class E>
struct EnumName {
  std::string_view name;     ///< scene files and CLI: GL's name, lower case, without GL_
  E value;                   ///< the enum value
  std::uint32_t gl;          ///< the GLenum that selects it; 0 where GL has none
  std::string_view glName;   ///< the GLenum as C code spells it ("GL_BACK"); "" where none
  std::string_view display;  ///< as captions and the studio print it
};

/// The spelling of `value` in `names` (any table of entries with .name and .value), or "" if it
/// has none.
template <class Entry, std::size_t N>
constexpr std::string_view nameOf(const std::array<Entry, N>& names, decltype(Entry::value) value) {
  for (const auto& n : names) {
    if (n.value == value) return n.name;
  }
  return {};
}

/// The entry of `value`, or null if the table has none.
template <class E, std::size_t N>
constexpr const EnumName<E>* entryOf(const std::array<EnumName<E>, N>& names, E value) {
  for (const auto& n : names) {
    if (n.value == value) return &n;
  }
  return nullptr;
}

/// The caption name of `value` ("" if it has none).
template <class E, std::size_t N>
constexpr std::string_view displayNameOf(const std::array<EnumName<E>, N>& names, E value) {
  const EnumName<E>* e = entryOf(names, value);
  return e ? e->display : std::string_view();
}

/// The GLenum of `value` (0 if it has none).
template <class E, std::size_t N>
constexpr std::uint32_t glOf(const std::array<EnumName<E>, N>& names, E value) {
  const EnumName<E>* e = entryOf(names, value);
  return e ? e->gl : 0;
}

/// The C spelling of `value`'s GLenum ("" if it has none).
template <class E, std::size_t N>
constexpr std::string_view glNameOf(const std::array<EnumName<E>, N>& names, E value) {
  const EnumName<E>* e = entryOf(names, value);
  return e ? e->glName : std::string_view();
}

/// The value named `name` (exactly, case-sensitive), if any.
template <class E, std::size_t N>
constexpr std::optional<E> fromName(const std::array<EnumName<E>, N>& names,
                                    std::string_view name) {
  for (const auto& n : names) {
    if (n.name == name) return n.value;
  }
  return std::nullopt;
}

/// The first value that GLenum `gl` selects, if any (0 selects none).
template <class E, std::size_t N>
constexpr std::optional<E> fromGl(const std::array<EnumName<E>, N>& names, std::uint32_t gl) {
  for (const auto& n : names) {
    if (gl != 0 && n.gl == gl) return n.value;
  }
  return std::nullopt;
}

/// Every name in table order: CLI11's IsMember lists, "expected one of" messages.
template <class Entry, std::size_t N>
std::vector<std::string> namesOf(const std::array<Entry, N>& names) {
  std::vector<std::string> out;
  out.reserve(N);
  for (const auto& n : names) out.emplace_back(n.name);
  return out;
}

/// Shadows have no GLenum of OpenGL's (GL_lightlab_shadow's live in glext_lightlab.h).
inline constexpr std::array<EnumName<ShadowMode>, 3> kShadowModeNames{{
    {"off", ShadowMode::Off, 0, "", "off"},
    {"map", ShadowMode::Map, 0, "", "shadow map"},
    {"ray", ShadowMode::Ray, 0, "", "shadow rays"},
}};
inline constexpr std::array<EnumName<ShadowFilter>, 3> kShadowFilterNames{{
    {"none", ShadowFilter::None, 0, "", "none"},
    {"pcf", ShadowFilter::Pcf, 0, "", "PCF"},
    {"pcss", ShadowFilter::Pcss, 0, "", "PCSS"},
}};

/// glShadeModel draws interpolated and Gouraud shading alike (GL_SMOOTH, with face or vertex
/// normals); Phong is the GL_lightlab_phong extension's GL_PHONG_LIGHTLAB.
inline constexpr std::array<EnumName<Shading>, 4> kShadingNames{{
    {"flat", Shading::Flat, 0x1D00, "GL_FLAT", "flat"},
    {"interpolated", Shading::Interpolated, 0x1D01, "GL_SMOOTH", "interpolated"},
    {"gouraud", Shading::Gouraud, 0x1D01, "GL_SMOOTH", "Gouraud"},
    {"phong", Shading::Phong, 0x1D02, "GL_PHONG_LIGHTLAB", "Phong"},
}};
/// glCullFace's argument (CullMode::None is glDisable(GL_CULL_FACE): no GLenum).
inline constexpr std::array<EnumName<CullMode>, 4> kCullNames{{
    {"none", CullMode::None, 0, "", "none"},
    {"back", CullMode::Back, 0x0405, "GL_BACK", "back"},
    {"front", CullMode::Front, 0x0404, "GL_FRONT", "front"},
    {"front_and_back", CullMode::FrontAndBack, 0x0408, "GL_FRONT_AND_BACK", "front and back"},
}};
inline constexpr std::array<EnumName<FrontFace>, 2> kFrontFaceNames{{
    {"ccw", FrontFace::CounterClockwise, 0x0901, "GL_CCW", "counter-clockwise"},
    {"cw", FrontFace::Clockwise, 0x0900, "GL_CW", "clockwise"},
}};
/// In enum order, which is GL's (GL_NEVER + i).
inline constexpr std::array<EnumName<DepthFunc>, 8> kDepthFuncNames{{
    {"never", DepthFunc::Never, 0x0200, "GL_NEVER", "never"},
    {"less", DepthFunc::Less, 0x0201, "GL_LESS", "less"},
    {"equal", DepthFunc::Equal, 0x0202, "GL_EQUAL", "equal"},
    {"lequal", DepthFunc::LessEqual, 0x0203, "GL_LEQUAL", "less or equal"},
    {"greater", DepthFunc::Greater, 0x0204, "GL_GREATER", "greater"},
    {"notequal", DepthFunc::NotEqual, 0x0205, "GL_NOTEQUAL", "not equal"},
    {"gequal", DepthFunc::GreaterEqual, 0x0206, "GL_GEQUAL", "greater or equal"},
    {"always", DepthFunc::Always, 0x0207, "GL_ALWAYS", "always"},
}};
inline constexpr std::array<EnumName<TextureFilter>, 2> kTextureFilterNames{{
    {"nearest", TextureFilter::Nearest, 0x2600, "GL_NEAREST", "nearest"},
    {"linear", TextureFilter::Linear, 0x2601, "GL_LINEAR", "linear"},
}};
inline constexpr std::array<EnumName<TextureWrap>, 2> kTextureWrapNames{{
    {"repeat", TextureWrap::Repeat, 0x2901, "GL_REPEAT", "repeat"},
    {"clamp_to_edge", TextureWrap::ClampToEdge, 0x812F, "GL_CLAMP_TO_EDGE", "clamp to edge"},
}};
inline constexpr std::array<EnumName<TexEnvMode>, 3> kTexEnvNames{{
    {"modulate", TexEnvMode::Modulate, 0x2100, "GL_MODULATE", "modulate"},
    {"replace", TexEnvMode::Replace, 0x1E01, "GL_REPLACE", "replace"},
    {"decal", TexEnvMode::Decal, 0x2101, "GL_DECAL", "decal"},
}};
/// glMaterial's and glColorMaterial's face (lighting/light_model.h).
inline constexpr std::array<EnumName<Face>, 3> kFaceNames{{
    {"front", Face::Front, 0x0404, "GL_FRONT", "front"},
    {"back", Face::Back, 0x0405, "GL_BACK", "back"},
    {"front_and_back", Face::FrontAndBack, 0x0408, "GL_FRONT_AND_BACK", "front and back"},
}};
/// glColorMaterial's mode (lighting/light_model.h).
inline constexpr std::array<EnumName<ColorMaterialMode>, 5> kColorMaterialModeNames{{
    {"emission", ColorMaterialMode::Emission, 0x1600, "GL_EMISSION", "emission"},
    {"ambient", ColorMaterialMode::Ambient, 0x1200, "GL_AMBIENT", "ambient"},
    {"diffuse", ColorMaterialMode::Diffuse, 0x1201, "GL_DIFFUSE", "diffuse"},
    {"specular", ColorMaterialMode::Specular, 0x1202, "GL_SPECULAR", "specular"},
    {"ambient_and_diffuse", ColorMaterialMode::AmbientAndDiffuse, 0x1602, "GL_AMBIENT_AND_DIFFUSE",
     "ambient and diffuse"},
}};

}  // namespace lightlab
