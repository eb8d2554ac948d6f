// GLSL 1.20 pieces of the per-pixel Phong programs that stand for lightlab's Phong shading on
// Mesa (llvmpipe): mesa_phong_test's (fixed-function light state, colour material) and
// lightlab-bench's (any number of lights in uniform arrays, textures). Each writes its own
// uniforms, light loop and main() around these; both follow lighting/shade.cpp line for line.
// Include after GL/gl.h and GL/glext.h (with GL_GLEXT_PROTOTYPES: libOSMesa exports GL 2.0).
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace lightlab::testing {

/// The vertex stage: eye-space position and normal out as (perspective-correct) varyings, the
/// normal transformed as the fixed-function pipeline does (GL 2.1 §2.11.3: the normal matrix,
/// then GL_RESCALE_NORMAL's factor, then GL_NORMALIZE; a zero normal stays zero); the vertex
/// colour and texture coordinates passed on.
inline constexpr const char* kPhongVertexShader = R"(#version 120
uniform bool normalizeNormal;
uniform bool rescaleNormal;
varying vec3 pEye;
varying vec3 nEye;
varying vec4 color;
varying vec2 st;
void main() {
  vec4 p = gl_ModelViewMatrix * gl_Vertex;
  pEye = p.xyz;
  vec3 n = gl_NormalMatrix * gl_Normal;
  if (rescaleNormal) n *= gl_NormalScale;
  if (normalizeNormal) {
    float len = length(n);
    if (len > 0.0) n /= len;
  }
  nEye = n;
  color = gl_Color;
  st = gl_MultiTexCoord0.st;
  gl_Position = gl_ProjectionMatrix * p;
}
)";

/// The fragment stage's varyings, material record and the helpers of shade.cpp.
inline constexpr const char* kPhongFragmentCommon = R"(
varying vec3 pEye;
varying vec3 nEye;
varying vec4 color;
varying vec2 st;

struct Mat {
  vec4 ambient;
  vec4 diffuse;
  vec4 specular;
  vec4 emission;
  float shininess;
};

// NaN fails both comparisons and becomes 0, as clamp01 in shade.cpp.
float clamp01(float v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }
vec3 clamp01(vec3 v) { return vec3(clamp01(v.x), clamp01(v.y), clamp01(v.z)); }

vec3 safeNormalize(vec3 v) {
  float len = length(v);
  return len > 0.0 ? v / len : vec3(0.0);
}

// x^e with the spec's limit 0^0 = 1; GLSL leaves pow(0, 0) (and pow of x <= 0) undefined.
float powLimit(float x, float e) {
  if (e == 0.0) return 1.0;
  return x > 0.0 ? pow(x, e) : 0.0;
}
)";

/// Compiles and links the two stages; throws std::runtime_error with the driver's log.
inline GLuint linkProgram(const std::string& vertex, const std::string& fragment) {
  // glGetShaderiv/InfoLog or glGetProgramiv/InfoLog: throws with the log unless `status` is set.
  auto check = [](GLuint object, auto getiv, auto getLog, GLenum status, const char* what) {
    GLint ok = 0;
    getiv(object, status, &ok);
    if (ok) return;
    std::array<char, 4096> log{};
    getLog(object, GLsizei(log.size()), nullptr, log.data());
    throw std::runtime_error(fmt::format("{} failed: {}", what, log.data()));
  };
  auto compile = [&](GLenum type, const std::string& source) {
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    check(shader, glGetShaderiv, glGetShaderInfoLog, GL_COMPILE_STATUS, "shader compile");
    return shader;
  };
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, vertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment));
  glLinkProgram(program);
  check(program, glGetProgramiv, glGetProgramInfoLog, GL_LINK_STATUS, "program link");
  return program;
}

}  // namespace lightlab::testing
