// Private to liblightlab-gl's entry points (api*.cpp; not installed): the names they use and the
// helpers more than one of them calls — record(), which runs a command through guarded()
// (entry.h) or into the display list being compiled, and GL 2.1 table 2.9's conversions.
#pragma once

#include <GL/gl.h>

#include <utility>

#include "lightlab/gl/entry.h"

namespace lightlab::gl::api {

using lightlab::gl::ArrayVertex;
using lightlab::gl::Context;
using lightlab::gl::guarded;
using lightlab::gl::QueryValue;
using lightlab::gl::TexImage;
using lightlab::gl::TexSubImage;

// The helpers the entry points call first run through guarded() themselves (entry_test's
// GlEntryPoints test knows them by name).

/// Runs (or records into the display list being compiled) a command on the current context.
template <class F>
void record(F&& command) {
  guarded([&](Context& c) { c.dispatch(std::forward<F>(command)); });
}

// GL 2.1 table 2.9: a signed integer colour component c maps to (2c + 1)/(2^32 − 1).
inline float intToFloat(GLint c) {
  return static_cast<float>((2.0 * c + 1.0) / 4294967295.0);
}

// Mesa's FLOAT_TO_INT, for colours returned as integers (GL 2.1 §6.1.2).
inline GLint floatToInt(double v) {
  return static_cast<GLint>(2147483647.0 * v);
}

// A GLdouble argument as the float the state keeps.
inline float f(double v) {
  return static_cast<float>(v);
}

}  // namespace lightlab::gl::api
