// Internal: how every exported C entry point (api.cpp, glu_glut.cpp, osmesa.cpp) reaches the
// library. No C++ exception may cross the C ABI — a C caller cannot catch it, and the process
// would end in std::terminate — so each entry point runs its body through guarded() or
// noThrow(), which turn an exception into a GL error (GL 2.1 §2.5) and a neutral return value.
// gl_test's GlEntryPoints test reads the sources and holds every entry point to this.
#pragma once

#include <GL/gl.h>

#include "lightlab/gl/current.h"

namespace lightlab::gl {

/// The GL error for the exception being handled; call it only inside a catch block.
/// GL_OUT_OF_MEMORY for an allocation that failed (std::bad_alloc, std::length_error: GL 2.1
/// §2.5 leaves the state undefined then, and the library keeps it consistent), and
/// GL_INVALID_OPERATION for anything else — a command that could not complete.
GLenum errorForCurrentException() noexcept;

/// Runs body(context) on the current context (nothing without one); an exception from body is
/// recorded as errorForCurrentException() and goes no further.
template <class F>
void guarded(F&& body) noexcept {
  Context* c = currentContext();
  if (c == nullptr) return;
  try {
    body(*c);
  } catch (...) {
    c->error(errorForCurrentException());
  }
}

/// The same for a command with a result: body's value, or `failed` without a context or after
/// an exception (recorded as above).
template <class R, class F>
R guarded(R failed, F&& body) noexcept {
  Context* c = currentContext();
  if (c == nullptr) return failed;
  try {
    return body(*c);
  } catch (...) {
    c->error(errorForCurrentException());
    return failed;
  }
}

/// For the OSMesa calls, which need no current context: runs body(); an exception is recorded
/// on the current context, if there is one, and goes no further.
template <class F>
void noThrow(F&& body) noexcept {
  try {
    body();
  } catch (...) {
    if (Context* c = currentContext()) c->error(errorForCurrentException());
  }
}

/// The same with a result: body's value, or `failed` after an exception.
template <class R, class F>
R noThrow(R failed, F&& body) noexcept {
  try {
    return body();
  } catch (...) {
    if (Context* c = currentContext()) c->error(errorForCurrentException());
    return failed;
  }
}

}  // namespace lightlab::gl
