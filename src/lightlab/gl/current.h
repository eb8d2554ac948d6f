// Internal: the calling thread's current context, as OSMesaMakeCurrent sets it, and the C entry
// points by name for OSMesaGetProcAddress. Every GL entry point does nothing without a context.
#pragma once

#include <GL/osmesa.h>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

/// The thread's current context, or null (then GL calls are ignored, glGetError returns 0).
Context* currentContext();

/// The exported GL, GLU and GLUT function called `name`, or null (api.cpp's table).
OSMESAproc glProcAddress(const char* name);

}  // namespace lightlab::gl
