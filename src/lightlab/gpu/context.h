// HeadlessContext: an OpenGL 3.3 core (or OpenGL ES 3.0) context with no window, through EGL —
// the surfaceless platform (EGL_MESA_platform_surfaceless) first, then a 1×1 pbuffer on the
// default display. For the CLI's `--renderer gpu` and the tests; the studio brings its own
// window context instead. In: nothing. Out: a context current on the creating thread.
#pragma once

#include <memory>
#include <string>

namespace lightlab::gpu {

enum class ContextApi {
  OpenGL33Core,  ///< desktop OpenGL 3.3 core profile (GlslDialect::Gl330Core)
  OpenGLES30,    ///< OpenGL ES 3.0 (GlslDialect::Es300)
};

class HeadlessContext {
 public:
  /// Makes a context of `api` and makes it current on this thread. Returns null when none can
  /// be made (no libEGL, no display, no matching context), with the reason in *whyNot when it
  /// is not null (e.g. "EGL: eglCreateContext failed (EGL_BAD_MATCH) on the surfaceless
  /// platform; ..."). Never throws for a missing driver.
  static std::unique_ptr<HeadlessContext> create(std::string* whyNot,
                                                 ContextApi api = ContextApi::OpenGL33Core);
  /// create(whyNot, ContextApi::OpenGLES30).
  static std::unique_ptr<HeadlessContext> createEs(std::string* whyNot) {
    return create(whyNot, ContextApi::OpenGLES30);
  }

  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// Makes this context current on the calling thread; false if EGL refuses.
  bool makeCurrent();
  ContextApi api() const { return api_; }
  /// How it was made and what it is, e.g. "EGL surfaceless: llvmpipe (LLVM 15.0.6), 4.5 (Core
  /// Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;  // EGLDisplay, EGLContext, EGLSurface (kept out of this header)
  void* context_ = nullptr;
  void* surface_ = nullptr;
  ContextApi api_ = ContextApi::OpenGL33Core;
  std::string description_;
};

}  // namespace lightlab::gpu
