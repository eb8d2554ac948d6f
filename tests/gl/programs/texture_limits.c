/* Texture size limits as llvmpipe answers them, without allocating a large texture on either
 * side. GL_MAX_TEXTURE_SIZE and the GL 1.2/1.3 limits; proxies at and over the maximum, level by
 * level and with a border; for every internal format the widest W such that a W x H proxy fits
 * (measured: llvmpipe 22.3 refuses a resource over 2 GiB, a proxy counted with its whole mipmap
 * chain, so the 8-byte formats show where: 16384 x 12284 RGBA16 fits, 16384 x 12285 does not);
 * and the real targets over that limit, which are GL_OUT_OF_MEMORY before anything is
 * allocated (under the default GL_NEAREST_MIPMAP_LINEAR the chain counts) and leave the texture
 * as it was. */
#include <stdio.h>
#include <string.h>

#include "harness.h"

static const GLint kFormats[] = {
    1,
    2,
    3,
    4,
    GL_ALPHA,
    GL_ALPHA4,
    GL_ALPHA8,
    GL_ALPHA12,
    GL_ALPHA16,
    GL_LUMINANCE,
    GL_LUMINANCE4,
    GL_LUMINANCE8,
    GL_LUMINANCE12,
    GL_LUMINANCE16,
    GL_LUMINANCE_ALPHA,
    GL_LUMINANCE4_ALPHA4,
    GL_LUMINANCE6_ALPHA2,
    GL_LUMINANCE8_ALPHA8,
    GL_LUMINANCE12_ALPHA4,
    GL_LUMINANCE12_ALPHA12,
    GL_LUMINANCE16_ALPHA16,
    GL_INTENSITY,
    GL_INTENSITY4,
    GL_INTENSITY8,
    GL_INTENSITY12,
    GL_INTENSITY16,
    GL_RGB,
    GL_R3_G3_B2,
    GL_RGB4,
    GL_RGB5,
    GL_RGB8,
    GL_RGB10,
    GL_RGB12,
    GL_RGB16,
    GL_RGBA,
    GL_RGBA2,
    GL_RGBA4,
    GL_RGB5_A1,
    GL_RGBA8,
    GL_RGB10_A2,
    GL_RGBA12,
    GL_RGBA16,
};

static GLint proxyWidth(GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h,
                        GLint border) {
  GLint got = -1;
  if (target == GL_PROXY_TEXTURE_1D) {
    glTexImage1D(target, level, internalFormat, w, border, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  } else {
    glTexImage2D(target, level, internalFormat, w, h, border, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  }
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &got);
  return got;
}

static void logProxy(const char* label, GLenum target, GLint level, GLint internalFormat, GLsizei w,
                     GLsizei h, GLint border) {
  GLint v[3];
  v[0] = proxyWidth(target, level, internalFormat, w, h, border);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, v + 1);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_BORDER, v + 2);
  logInts(label, 3, v);
  expectError(label, GL_NO_ERROR);
}

/* The widest W in [0, 16384] whose W x height proxy at `level` fits (fitting is monotonic). */
static GLint widestFitting(GLint internalFormat, GLsizei height, GLint level) {
  GLint lo = 0, hi = 16384;
  if (proxyWidth(GL_PROXY_TEXTURE_2D, level, internalFormat, hi, height, 0) == hi) return hi;
  while (hi - lo > 1) {
    const GLint mid = lo + (hi - lo) / 2;
    if (proxyWidth(GL_PROXY_TEXTURE_2D, level, internalFormat, mid, height, 0) == mid) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

static void logLevel0(const char* label) {
  GLint v[3];
  GLubyte texels[16];
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, v);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, v + 1);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, v + 2);
  logInts(label, 3, v);
  memset(texels, 0, sizeof texels);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  {
    GLint t[16];
    int i;
    for (i = 0; i < 16; ++i) t[i] = texels[i];
    logInts("  texels", 16, t);
  }
}

static void draw(void) {
  static const GLubyte kTexels[16] = {10, 20,  30,  40,  50,  60,  70,  80,
                                      90, 100, 110, 120, 130, 140, 150, 160};
  GLint v[4];
  char label[96];
  size_t i;

  glGetIntegerv(GL_MAX_TEXTURE_SIZE, v);
  logInts("MAX_TEXTURE_SIZE", 1, v);
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, v);
  logInts("MAX_3D_TEXTURE_SIZE", 1, v);
  expectError("MAX_3D_TEXTURE_SIZE", GL_NO_ERROR);
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, v);
  logInts("MAX_CUBE_MAP_TEXTURE_SIZE", 1, v);
  expectError("MAX_CUBE_MAP_TEXTURE_SIZE", GL_NO_ERROR);

  /* Proxies: the size legal and the chain fitting, or the proxy cleared (no error). */
  logProxy("proxy 2D 16384 x 16384 RGBA8", GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0);
  logProxy("proxy 2D 16384 x 8192 RGBA8", GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 8192, 0);
  logProxy("proxy 2D 16384 x 8192 RGBA16", GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 8192, 0);
  logProxy("proxy 2D 16384 x 16384 LUMINANCE8", GL_PROXY_TEXTURE_2D, 0, GL_LUMINANCE8, 16384, 16384,
           0);
  logProxy("proxy 2D 16385 x 1", GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16385, 1, 0);
  logProxy("proxy 2D 16384 x 1", GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 1, 0);
  logProxy("proxy 2D 16386 x 4 border 1", GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16386, 4, 1);
  logProxy("proxy 2D 16387 x 4 border 1", GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16387, 4, 1);
  logProxy("proxy 2D level 1 8192 x 8192", GL_PROXY_TEXTURE_2D, 1, GL_RGBA8, 8192, 8192, 0);
  logProxy("proxy 2D level 1 8193 x 1", GL_PROXY_TEXTURE_2D, 1, GL_RGBA8, 8193, 1, 0);
  logProxy("proxy 2D level 14 1 x 1", GL_PROXY_TEXTURE_2D, 14, GL_RGBA8, 1, 1, 0);
  logProxy("proxy 2D level 14 2 x 1", GL_PROXY_TEXTURE_2D, 14, GL_RGBA8, 2, 1, 0);
  logProxy("proxy 1D 16384", GL_PROXY_TEXTURE_1D, 0, GL_RGBA16, 16384, 1, 0);
  logProxy("proxy 1D 16385", GL_PROXY_TEXTURE_1D, 0, GL_RGBA8, 16385, 1, 0);
  logProxy("proxy 1D 16386 border 1", GL_PROXY_TEXTURE_1D, 0, GL_RGBA8, 16386, 1, 1);
  logProxy("proxy 1D level 14 1", GL_PROXY_TEXTURE_1D, 14, GL_RGBA8, 1, 1, 0);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 15, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("proxy 2D level 15", GL_INVALID_VALUE);

  /* Every internal format: the widest W x 16384 and W x 12345 proxies that fit, at levels 0
   * and 1 (whose chain starts at the level's size). */
  for (i = 0; i < sizeof kFormats / sizeof kFormats[0]; ++i) {
    v[0] = widestFitting(kFormats[i], 16384, 0);
    v[1] = widestFitting(kFormats[i], 12345, 0);
    v[2] = widestFitting(kFormats[i], 8192, 1);
    sprintf(label, "internal format 0x%04x: widest W x 16384, W x 12345, level 1 W x 8192",
            (unsigned)kFormats[i]);
    logInts(label, 3, v);
  }
  expectError("the proxies", GL_NO_ERROR);

  /* Real textures: over the size GL_INVALID_VALUE, over llvmpipe's storage GL_OUT_OF_MEMORY,
   * and either way the image defined before is still there. (Every size here is refused: one
   * that fits would allocate up to 2 GiB on either side.) */
  glBindTexture(GL_TEXTURE_2D, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTexels);
  logLevel0("2 x 2 defined");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("16384 x 16384 RGBA16, mipmapping filter", harnessErrorName(glGetError()));
  logLevel0("  after");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB16, 16384, 12285, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("16384 x 12285 RGB16, mipmapping filter", harnessErrorName(glGetError()));
  logLevel0("  after");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("16385 x 1", harnessErrorName(glGetError()));
  logLevel0("  after");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16384, 16385, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("16384 x 16385", harnessErrorName(glGetError()));
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8193, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("level 1 8193 x 8192", harnessErrorName(glGetError()));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, 0x1234, GL_UNSIGNED_BYTE, NULL);
  logText("16384 x 16384 RGBA16, bad format", harnessErrorName(glGetError()));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 0, 0, 16384, 16384, 0);
  logText("glCopyTexImage2D 16384 x 16384 RGBA16, mipmapping", harnessErrorName(glGetError()));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 0, 0, 16385, 4, 0);
  logText("glCopyTexImage2D 16385 x 4", harnessErrorName(glGetError()));
  logLevel0("  after");
  /* Compiled, the error is the call's. */
  glNewList(1, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glEndList();
  logText("compiled", harnessErrorName(glGetError()));
  glCallList(1);
  logText("called", harnessErrorName(glGetError()));
  logLevel0("  after");
  glBindTexture(GL_TEXTURE_1D, 2);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA16, 16385, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("1D 16385", harnessErrorName(glGetError()));
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA16, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("1D 16384 RGBA16", harnessErrorName(glGetError()));
  /* Drawing with the 2 x 2 texture still works. */
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(-1.0f, -1.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(1.0f, -1.0f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(1.0f, 1.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  expectPixel("the 2 x 2 texture's first texel", 4, 4, 10, 20, 30, 40, 0);
  expectError("the draw", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
