/* lightlab's OpenGL extensions: per-pixel (Phong) shading, the lecture's textbook lighting
 * equation and shadow maps, for programs linked against liblightlab-gl. All are off by default,
 * so an OpenGL program that never names these enums gets OpenGL's result. Plain C, includable
 * from C and C++.
 *
 * The values sit next to GL_FLAT (0x1D00) and GL_SMOOTH (0x1D01) in the shading-model block and
 * are defined by no Khronos header on this system (GL/gl.h, GL/glext.h, GL/glcorearb.h, GLES*);
 * Mesa rejects all of them with GL_INVALID_ENUM, so a program can probe for them. */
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

/* The extension's name in glGetString(GL_EXTENSIONS). */
#define GL_LIGHTLAB_shadows 1

/* glEnable(GL_SHADOWS_LIGHTLAB): shadow maps for the lit triangles (drawn with GL_LIGHTING on):
 * each enabled light's diffuse and specular terms are scaled by its visibility from the
 * fragment (0..1, looked up in depth images drawn from the light), as `lightlab render` draws
 * scenes with "shadows": {"mode": "map"} — directional lights orthographic (fitted to the view
 * when the lit draws share one glFrustum/glOrtho/gluPerspective projection), spots up to 60° by
 * one perspective map, wider spots and point lights by a cube. Maps need every caster first: while
 * enabled, primitives are recorded, not drawn, and drawn with their shadows at the frame's end —
 * glFlush, glFinish, glClear, glReadPixels, OSMesa's copies of the buffer and
 * glDisable(GL_SHADOWS_LIGHTLAB). Every lit triangle recorded since then casts shadows and
 * receives them; unlit triangles, lines and points do neither. The maps are in eye space, where
 * GL keeps its lights: bias and sizes are in eye-space units. Gouraud and flat shading are lit
 * at the vertices per light and combined per fragment (to ±1/255 of GL's colour where lit).
 * glIsEnabled and glGetBooleanv report it; display lists record it.
 *
 * Per light, glLighti / glLightf / glGetLight{i,f}v:
 *   GL_SHADOWS_LIGHTLAB          GL_TRUE (default) or GL_FALSE: whether this light casts shadows
 *   GL_SHADOW_MAP_SIZE_LIGHTLAB  texels per side, an integer in [16, 8192] (default 2048)
 *   GL_SHADOW_BIAS_LIGHTLAB      [0, 10] eye-space units along the ray to the light (0.002)
 * For all lights, glLightModeli / glGetIntegerv:
 *   GL_SHADOW_PCF_SIZE_LIGHTLAB  percentage-closer filter taps per side, [1, 15] (default 3;
 *                                1: one tap, hard shadows)
 * Values outside those ranges are GL_INVALID_VALUE (nothing changes). */
#define GL_SHADOWS_LIGHTLAB 0x1D06
#define GL_SHADOW_MAP_SIZE_LIGHTLAB 0x1D07
#define GL_SHADOW_BIAS_LIGHTLAB 0x1D08
#define GL_SHADOW_PCF_SIZE_LIGHTLAB 0x1D09

#endif
