/* Sanitizer builds of the GLUT programs' Mesa side only (linked with -Wl,--wrap=glutInit):
 * glutInit loads Mesa's GLX driver (swrast_dri.so), which is unloaded again before the process
 * ends; LeakSanitizer's exit-time report then cannot name the library of a block the driver
 * keeps for the process, and whether such a block is reported at all depends on stray pointers
 * (it was, on an AVX2-only host). Pinned after glutInit, the driver stays mapped: its blocks stay
 * reachable from its data, or are named and suppressed (cmake/lsan.supp). As
 * src/lightlab/gpu/context.cpp does for the EGL driver. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <string.h>

void __real_glutInit(int* argc, char** argv);
void __wrap_glutInit(int* argc, char** argv);

static int pinDriverLibrary(struct dl_phdr_info* info, size_t size, void* data) {
  static const char* const libraries[] = {"_dri.so",  "libGLX_mesa", "libgallium",
                                          "libglapi", "libLLVM",     "libd3d12"};
  size_t i;
  (void)size;
  (void)data;
  if (info->dlpi_name == NULL) return 0;
  for (i = 0; i < sizeof libraries / sizeof libraries[0]; ++i) {
    if (strstr(info->dlpi_name, libraries[i]) != NULL) {
      dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
    }
  }
  return 0;
}

void __wrap_glutInit(int* argc, char** argv) {
  __real_glutInit(argc, argv);
  dl_iterate_phdr(pinDriverLibrary, NULL);
}
