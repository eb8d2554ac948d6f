/* lightlab's OpenGL extensions: per-pixel (Phong) shading and the lecture's textbook lighting
 * equation, for programs linked against liblightlab-gl. Both are off by default, so an OpenGL
 * program that never names these enums gets OpenGL's result. Plain C, includable from C and C++.
 *
 * The values sit next to GL_FLAT (0x1D00) and GL_SMOOTH (0x1D01) in the shading-model block and
 * are defined by no Khronos header on this system (GL/gl.h, GL/glext.h, GL/glcorearb.h, GLES*);
 * Mesa rejects all four with GL_INVALID_ENUM, so a program can probe for them. */
#ifndef LIGHTLAB_GL_GLEXT_LIGHTLAB_H
#define LIGHTLAB_GL_GLEXT_LIGHTLAB_H

/* The extension's name in glGetString(GL_EXTENSIONS). */
#define GL_LIGHTLAB_per_pixel_lighting 1

/* glShadeModel(GL_PHONG_LIGHTLAB): interpolate eye position, normal and colour, and light every
 * fragment with the same equation (renormalized normal). Without GL_LIGHTING it shades as
 * GL_SMOOTH. glGetIntegerv(GL_SHADE_MODEL) returns it. */
#define GL_PHONG_LIGHTLAB 0x1D02

/* glLightModeli(GL_LIGHT_MODEL_VARIANT_LIGHTLAB, v), v = GL_OPENGL_LIGHTLAB (the default: GL 2.1
 * §2.14.1, Blinn half vector, unclamped attenuation) or GL_TEXTBOOK_LIGHTLAB (the lecture's slide
 * form: reflection vector (R·V)^s and attenuation min(1/(c1 + c2·d + c3·d²), 1)). Any other value
 * is GL_INVALID_ENUM. Queried with glGetIntegerv(GL_LIGHT_MODEL_VARIANT_LIGHTLAB). */
#define GL_LIGHT_MODEL_VARIANT_LIGHTLAB 0x1D03
#define GL_OPENGL_LIGHTLAB 0x1D04
#define GL_TEXTBOOK_LIGHTLAB 0x1D05

#endif
