#include "lightlab/gpu/context.h"

#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <link.h>

#include <map>
#include <mutex>
#include <vector>

#include <fmt/format.h>

namespace lightlab::gpu {
namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      return fmt::format("EGL error {:#x}", e);
  }
}

// eglTerminate ends every context on a display, and EGL displays are per process: count the
// HeadlessContexts per display and terminate with the last one.
std::mutex displayMutex;
std::map<EGLDisplay, int> displayUsers;

void retainDisplay(EGLDisplay d) {
  const std::lock_guard<std::mutex> lock(displayMutex);
  ++displayUsers[d];
}

void releaseDisplay(EGLDisplay d) {
  const std::lock_guard<std::mutex> lock(displayMutex);
  if (--displayUsers[d] == 0) {
    displayUsers.erase(d);
    eglTerminate(d);
  }
}

#if LIGHTLAB_SANITIZE
// Sanitizer builds only: keeps the OpenGL driver's libraries loaded until the process ends. Mesa
// unloads them at eglTerminate, and LeakSanitizer's exit-time report then cannot name the
// library of a block the driver keeps for the process (cmake/lsan.supp suppresses those by
// library name): whether such a block is reported depended on stray pointers, so on the build.
void pinDriverLibraries() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        const std::string name = info->dlpi_name != nullptr ? info->dlpi_name : "";
        for (const char* lib : {"libEGL_mesa", "libgallium", "libglapi", "libLLVM", "_dri.so"}) {
          if (name.find(lib) != std::string::npos) {
            dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
          }
        }
        return 0;
      },
      nullptr);
}
#endif

std::vector<EGLint> contextAttributes(ContextApi api) {
  if (api == ContextApi::OpenGLES30) {
    return {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  }
  return {EGL_CONTEXT_MAJOR_VERSION,
          3,
          EGL_CONTEXT_MINOR_VERSION,
          3,
          EGL_CONTEXT_OPENGL_PROFILE_MASK,
          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
          EGL_NONE};
}

struct Made {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

// The surfaceless platform: no configs, no surfaces (EGL_KHR_no_config_context,
// EGL_KHR_surfaceless_context).
bool trySurfaceless(ContextApi api, Made& made, std::string& why) {
  if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless") ||
      !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base")) {
    why = "no EGL_MESA_platform_surfaceless";
    return false;
  }
  EGLDisplay d =
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) {
    why = fmt::format("eglGetPlatformDisplayEXT failed ({})", eglErrorName(eglGetError()));
    return false;
  }
  if (!eglInitialize(d, nullptr, nullptr)) {
    why = fmt::format("eglInitialize failed ({})", eglErrorName(eglGetError()));
    return false;
  }
  retainDisplay(d);
  if (!epoxy_has_egl_extension(d, "EGL_KHR_no_config_context") ||
      !epoxy_has_egl_extension(d, "EGL_KHR_surfaceless_context")) {
    why = "no EGL_KHR_no_config_context or EGL_KHR_surfaceless_context";
    releaseDisplay(d);
    return false;
  }
  const bool es = api == ContextApi::OpenGLES30;
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) {
    why = fmt::format("eglBindAPI failed ({})", eglErrorName(eglGetError()));
    releaseDisplay(d);
    return false;
  }
  const std::vector<EGLint> attributes = contextAttributes(api);
  EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes.data());
  if (c == EGL_NO_CONTEXT) {
    why = fmt::format("eglCreateContext failed ({})", eglErrorName(eglGetError()));
    releaseDisplay(d);
    return false;
  }
  if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
    why = fmt::format("eglMakeCurrent failed ({})", eglErrorName(eglGetError()));
    eglDestroyContext(d, c);
    releaseDisplay(d);
    return false;
  }
  made = {d, c, EGL_NO_SURFACE};
  return true;
}

// The default display with a 1×1 pbuffer (drivers without the surfaceless platform).
bool tryPbuffer(ContextApi api, Made& made, std::string& why) {
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d == EGL_NO_DISPLAY) {
    why = "eglGetDisplay(EGL_DEFAULT_DISPLAY) failed";
    return false;
  }
  if (!eglInitialize(d, nullptr, nullptr)) {
    why = fmt::format("eglInitialize failed ({})", eglErrorName(eglGetError()));
    return false;
  }
  retainDisplay(d);
  const bool es = api == ContextApi::OpenGLES30;
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(d, configAttributes, &config, 1, &count) || count < 1) {
    why = "no pbuffer config";
    releaseDisplay(d);
    return false;
  }
  const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
  EGLSurface s = eglCreatePbufferSurface(d, config, pbufferAttributes);
  if (s == EGL_NO_SURFACE) {
    why = fmt::format("eglCreatePbufferSurface failed ({})", eglErrorName(eglGetError()));
    releaseDisplay(d);
    return false;
  }
  const std::vector<EGLint> attributes = contextAttributes(api);
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) {
    why = fmt::format("eglBindAPI failed ({})", eglErrorName(eglGetError()));
    eglDestroySurface(d, s);
    releaseDisplay(d);
    return false;
  }
  EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, attributes.data());
  if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, s, s, c)) {
    why = fmt::format("eglCreateContext/eglMakeCurrent failed ({})", eglErrorName(eglGetError()));
    if (c != EGL_NO_CONTEXT) eglDestroyContext(d, c);
    eglDestroySurface(d, s);
    releaseDisplay(d);
    return false;
  }
  made = {d, c, s};
  return true;
}

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::string* whyNot, ContextApi api) {
  auto fail = [&](const std::string& why) {
    if (whyNot != nullptr) *whyNot = why;
    return std::unique_ptr<HeadlessContext>();
  };
  // libepoxy aborts the process when it cannot load libEGL; ask the loader first.
  void* libEgl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL);
  if (libEgl == nullptr) return fail("no OpenGL context: libEGL.so.1 cannot be loaded");
  dlclose(libEgl);

  Made made;
  std::string whySurfaceless, whyPbuffer;
  const char* how = "EGL surfaceless";
  if (!trySurfaceless(api, made, whySurfaceless)) {
    how = "EGL pbuffer";
    if (!tryPbuffer(api, made, whyPbuffer)) {
      return fail(fmt::format(
          "no OpenGL {} context: surfaceless platform: {}; default display with a pbuffer: {}",
          api == ContextApi::OpenGLES30 ? "ES 3.0" : "3.3 core", whySurfaceless, whyPbuffer));
    }
  }
#if LIGHTLAB_SANITIZE
  pinDriverLibraries();
#endif
  std::unique_ptr<HeadlessContext> ctx(new HeadlessContext);
  ctx->display_ = made.display;
  ctx->context_ = made.context;
  ctx->surface_ = made.surface;
  ctx->api_ = api;
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return s != nullptr ? std::string(s) : std::string("?");
  };
  ctx->description_ = fmt::format("{}: {}, {}", how, str(GL_RENDERER), str(GL_VERSION));
  return ctx;
}

HeadlessContext::~HeadlessContext() {
  auto* d = static_cast<EGLDisplay>(display_);
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) {
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(d, static_cast<EGLContext>(context_));
  if (surface_ != nullptr) eglDestroySurface(d, static_cast<EGLSurface>(surface_));
  releaseDisplay(d);
}

bool HeadlessContext::makeCurrent() {
  // eglBindAPI is per thread: a context of the other API may have been current here.
  eglBindAPI(api_ == ContextApi::OpenGLES30 ? EGL_OPENGL_ES_API : EGL_OPENGL_API);
  auto* s = static_cast<EGLSurface>(surface_);
  return eglMakeCurrent(static_cast<EGLDisplay>(display_), s, s,
                        static_cast<EGLContext>(context_)) == EGL_TRUE;
}

}  // namespace lightlab::gpu
