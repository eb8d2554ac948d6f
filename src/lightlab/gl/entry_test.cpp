// The C ABI as hostile callers use it: every exported entry point runs through entry.h's guard
// (read from the sources), an exception inside a command becomes a GL error, glTexImage2D
// rejects sizes over GL_MAX_TEXTURE_SIZE and over llvmpipe's storage before allocating anything
// and leaves the texture as it was when an allocation fails, NULL pointers get what
// Mesa gives them (or are ignored where Mesa would read through them), and glDeleteLists is
// bounded by the lists there are. Calls that crashed run in a child process (gtest's death
// tests), so that a crash fails that test, not the test program.
#include <GL/freeglut_std.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lightlab/gl/context.h"
#include "lightlab/gl/current.h"

namespace lightlab::gl {
namespace {

constexpr auto kNoError = static_cast<GLenum>(GL_NO_ERROR);

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

std::string readSource(const std::string& name) {
  std::ifstream in(std::string(LIGHTLAB_GL_SOURCE_DIR) + "/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// (Plain string scanning: GCC 12's std::regex warns under the sanitizers' -O1 -Werror.)

bool isIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

/// The identifier at text[at], or "".
std::string identifierAt(const std::string& text, std::size_t at) {
  std::size_t end = at;
  while (end < text.size() && isIdentifierChar(text[end])) ++end;
  return text.substr(at, end - at);
}

/// The first statement of the function body that starts at text[open] ('{'), without
/// comments and leading blanks.
std::string firstStatement(const std::string& text, std::size_t open) {
  std::string body;
  for (std::size_t i = open + 1; i < text.size() && i < open + 2000; ++i) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    }
    body += text[i];
  }
  const std::size_t start = body.find_first_not_of(" \n");
  const std::size_t end = body.find(';', start);
  return body.substr(start, end - start + 1);
}

/// `first` without a leading NULL test: `if (p) `, `if (!p) return;` or `if (p) {`.
std::string withoutPointerTest(const std::string& first) {
  if (!first.starts_with("if (")) return first;
  std::size_t at = 4;
  if (first[at] == '!') ++at;
  const std::string name = identifierAt(first, at);
  at += name.size();
  if (name.empty() || first.compare(at, 2, ") ") != 0) return first;
  at += 2;
  if (first.compare(at, 7, "return;") == 0) {
    at += 7;
  } else if (first[at] == '{') {
    ++at;
  }
  return first.substr(first.find_first_not_of(" \n", at));
}

// Every exported entry point's first statement is a call through the guard: guarded() or
// noThrow() (entry.h), a helper of api*.cpp that is itself guarded, or another entry point —
// optionally behind a NULL test (`if (v) ...` or `if (!v) return;`).
TEST(GlEntryPoints, EveryEntryPointRunsThroughTheGuard) {
  const std::string guardedHelpers[] = {
      "record", "vertex",    "color", "normal",        "texCoord", "getValues",         "rect",
      "rectv",  "clipPlane", "index", "multiTexCoord", "imaging",  "unsupportedTexture"};
  std::set<std::string> names;
  int entryPoints = 0;
  // api.cpp and the api_*.cpp beside it (api_common.h: the helpers they share).
  std::set<std::string> files = {"api_common.h", "glu_glut.cpp", "osmesa.cpp"};
  for (const auto& entry : std::filesystem::directory_iterator(LIGHTLAB_GL_SOURCE_DIR)) {
    const std::string file = entry.path().filename().string();
    if (file.starts_with("api") && file.ends_with(".cpp")) files.insert(file);
  }
  EXPECT_GT(files.size(), 4u) << "no api*.cpp in " << LIGHTLAB_GL_SOURCE_DIR;
  std::string api;  // every api*.cpp, where the guarded helpers are defined
  for (const std::string& file : files) {
    const std::string text = readSource(file);
    ASSERT_FALSE(text.empty()) << file;
    if (file.starts_with("api")) api += text;
    for (const std::string marker : {"GLAPIENTRY ", "FGAPIENTRY "}) {
      for (std::size_t at = text.find(marker); at != std::string::npos;
           at = text.find(marker, at + 1)) {
        const std::string name = identifierAt(text, at + marker.size());
        const std::size_t paren = at + marker.size() + name.size();
        if (name.empty() || text.compare(paren, 1, "(") != 0) continue;
        // A definition (its parameter list followed by a body), not a declaration.
        const std::size_t close = text.find(')', paren);
        const std::size_t open = text.find_first_not_of(" \n", close + 1);
        if (open == std::string::npos || text[open] != '{') continue;
        ++entryPoints;
        names.insert(name);
        std::string first = withoutPointerTest(firstStatement(text, open));
        bool ok = first.starts_with("guarded(") || first.starts_with("return guarded(") ||
                  first.starts_with("lightlab::gl::noThrow(") ||
                  first.starts_with("return lightlab::gl::noThrow(");
        if (first.starts_with("return ")) first = first.substr(7);
        const std::string callee = identifierAt(first, 0);
        ok = ok || ((callee.starts_with("gl") || callee.starts_with("OSMesa")) &&
                    first.compare(callee.size(), 1, "(") == 0);
        for (const std::string& helper : guardedHelpers) {
          ok = ok || first.starts_with(helper + "(");
        }
        EXPECT_TRUE(ok) << file << ": " << name << " starts with `" << first << "`";
        // GL, GLU and GLUT entry points are also in OSMesaGetProcAddress's table.
        if (!name.starts_with("OSMesa")) {
          EXPECT_NE(glProcAddress(name.c_str()), nullptr) << name << " is not in procs.cpp";
        }
      }
    }
  }
  EXPECT_GT(entryPoints, 180);
  EXPECT_EQ(static_cast<int>(names.size()), entryPoints) << "one definition each";
  // The helpers the entry points may call first are guarded themselves.
  for (const std::string& helper : guardedHelpers) {
    const std::size_t def = api.find("\nvoid " + helper + "(");
    ASSERT_NE(def, std::string::npos) << helper;
    const std::size_t open = api.find(") {", def) + 2;
    const std::string first = firstStatement(api, open);
    EXPECT_TRUE(first.starts_with("guarded(") || first.starts_with("record("))
        << helper << " starts with `" << first << "`";
  }
}

/// An OSMesa context current for the test's lifetime.
class Current {
 public:
  Current() : buffer_(16 * 16 * 4, 0) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (ctx_ != nullptr) OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16);
  }
  ~Current() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  Current(const Current&) = delete;
  Current& operator=(const Current&) = delete;
  bool ok() const { return ctx_ != nullptr && currentContext() != nullptr; }

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

/// A sink that throws what `thrower` throws when a triangle reaches it.
struct ThrowingSink final : PrimitiveSink {
  std::function<void()> thrower;
  void setState(const raster::PipelineState&) override {}
  void triangle(const raster::PipelineVertex&, const raster::PipelineVertex&,
                const raster::PipelineVertex&, int) override {
    thrower();
  }
  void line(const raster::PipelineVertex&, const raster::PipelineVertex&) override {}
  void point(const raster::PipelineVertex&) override {}
};

void triangle() {
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(1, 0);
  glVertex2f(0, 1);
  glEnd();
}

TEST(GlEntryPoints, AnExceptionInACommandIsAGlErrorAndTheContextGoesOn) {
  Current current;
  ASSERT_TRUE(current.ok());
  ThrowingSink sink;
  currentContext()->setSink(&sink);
  sink.thrower = [] { throw std::bad_alloc(); };
  triangle();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_OUT_OF_MEMORY));
  sink.thrower = [] { throw std::length_error("vector"); };
  triangle();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_OUT_OF_MEMORY));
  sink.thrower = [] { throw std::runtime_error("anything else"); };
  triangle();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  // Thrown while a display list replays: the replay unwinds, and lists compile afterwards.
  const GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  triangle();
  glEndList();
  glCallList(list);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glNewList(list + 1, GL_COMPILE);
  glColor3f(0.25f, 0.5f, 0.75f);
  glEndList();
  GLfloat colour[4] = {};
  glGetFloatv(GL_CURRENT_COLOR, colour);
  EXPECT_EQ(colour[0], 1.0f) << "compiled, not executed";
  glCallList(list + 1);
  glGetFloatv(GL_CURRENT_COLOR, colour);
  EXPECT_EQ(colour[0], 0.25f);
  EXPECT_EQ(glGetError(), kNoError);
  currentContext()->setSink(nullptr);
}

/// Limits the process's address space to what it uses now plus `extra` bytes.
bool limitAddressSpace(rlim_t extra) {
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  statm >> pages;
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max =
      static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + extra;
  return setrlimit(RLIMIT_AS, &limit) == 0;
}

// Runs `calls` in a child process with a fresh current context: a crash or an abort fails
// the test; `calls` returns whether everything it checked held.
void expectSurvives(const std::function<bool()>& calls) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        Current current;
        std::_Exit(current.ok() && calls() ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}

bool errorIs(GLenum want) {
  return glGetError() == want;
}

// A 2 x 2 texture whose level 0 reads back as `texels` (8 values: the first two texels).
bool levelZeroIs(const std::vector<GLubyte>& texels) {
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  std::vector<GLubyte> got(16, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  return w == 2 && h == 2 && std::equal(texels.begin(), texels.end(), got.begin());
}

const std::vector<GLubyte> kTwoByTwo = {10, 20,  30,  40,  50,  60,  70,  80,
                                        90, 100, 110, 120, 130, 140, 150, 160};

TEST(GlEntryPoints, TexImageRejectsSizesOverTheMaximumBeforeAllocating) {
  // Nothing here allocates more than a few bytes (so the sanitizer builds run it too): sizes
  // over GL_MAX_TEXTURE_SIZE are GL_INVALID_VALUE, and sizes llvmpipe cannot store (over 2 GiB
  // with the mipmap chain a mipmapping filter needs) GL_OUT_OF_MEMORY, both before anything is
  // read or allocated; proxies answer as Mesa's.
  expectSurvives([] {
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    if (max != 16384) return false;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTwoByTwo.data());
    // 1048576² RGBA8 is 4 TiB: std::bad_alloc reached the caller as std::terminate (SIGABRT).
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    if (!errorIs(GL_INVALID_VALUE)) return false;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16385, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (!errorIs(GL_INVALID_VALUE)) return false;
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 8193, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (!errorIs(GL_INVALID_VALUE)) return false;
    // 16384² GL_RGBA16 with its chain is 2.7 GiB: GL_OUT_OF_MEMORY, the pixels never read (a
    // 16-byte array stands for them).
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 kTwoByTwo.data());
    if (!errorIs(GL_OUT_OF_MEMORY)) return false;
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 0, 0, 16384, 16384, 0);
    if (!errorIs(GL_OUT_OF_MEMORY) || !levelZeroIs(kTwoByTwo)) return false;
    // Proxies: legal and fitting, or cleared.
    GLint w = -1;
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    if (w != 16384) return false;
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 12285, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    if (w != 0) return false;
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 12284, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    return w == 16384 && errorIs(GL_NO_ERROR);
  });
}

TEST(GlEntryPoints, ATextureWhoseAllocationFailsIsOutOfMemoryAndUnchanged) {
  if (kSanitized) GTEST_SKIP() << "the sanitizers' allocator aborts on a failed allocation";
  // Under 256 MiB of address space more than the process has: 16384² GL_RGBA8 fits llvmpipe
  // (1 GiB) but not the process: std::bad_alloc becomes GL_OUT_OF_MEMORY and the 2 × 2 image
  // stays, under GL_LINEAR and under the default mipmapping filter, and from a display list.
  expectSurvives([] {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTwoByTwo.data());
    if (!limitAddressSpace(rlim_t{256} << 20)) return false;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (!errorIs(GL_OUT_OF_MEMORY) || !levelZeroIs(kTwoByTwo)) return false;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 16384, 16384, 0);
    if (!errorIs(GL_OUT_OF_MEMORY) || !levelZeroIs(kTwoByTwo)) return false;
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glEndList();
    if (!errorIs(GL_NO_ERROR)) return false;
    glCallList(list);
    if (!errorIs(GL_OUT_OF_MEMORY) || !levelZeroIs(kTwoByTwo)) return false;
    // The texture still draws, and a small image can still be defined.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, kTwoByTwo.data());
    return errorIs(GL_NO_ERROR);
  });
}

TEST(GlEntryPoints, AnAllocationThatFailsIsOutOfMemory) {
  if (kSanitized) GTEST_SKIP() << "the sanitizers' allocator aborts on a failed allocation";
  expectSurvives([] {
    // glDrawElements reads every element first (a display list keeps the values): 2^31 of them
    // do not fit in 256 MiB.
    if (!limitAddressSpace(rlim_t{256} << 20)) return false;
    static const GLfloat vertices[9] = {};
    static const GLubyte indices[4] = {};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, vertices);
    glDrawElements(GL_POINTS, INT_MAX, GL_UNSIGNED_BYTE, indices);
    return errorIs(GL_OUT_OF_MEMORY);
  });
}

TEST(GlEntryPoints, NullMatricesAreIgnoredAsMesaIgnoresThem) {
  expectSurvives([] {
    glTranslatef(1, 2, 3);
    glLoadMatrixf(nullptr);
    glLoadMatrixd(nullptr);
    glMultMatrixf(nullptr);
    glMultMatrixd(nullptr);
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    return errorIs(GL_NO_ERROR) && m[12] == 1 && m[13] == 2 && m[14] == 3 && m[0] == 1;
  });
}

TEST(GlEntryPoints, NullTextureNamesAreIgnoredAsMesaIgnoresThem) {
  expectSurvives([] {
    glGenTextures(2, nullptr);
    const bool gen = errorIs(GL_NO_ERROR);
    glDeleteTextures(2, nullptr);
    const bool del = errorIs(GL_NO_ERROR);
    glGenTextures(-1, nullptr);  // n is checked first
    return gen && del && errorIs(GL_INVALID_VALUE);
  });
}

// Mesa reads through these pointers (and crashes); here the call is ignored and the state kept.
TEST(GlEntryPoints, NullParameterArraysLeaveTheStateAlone) {
  expectSurvives([] {
    glLightfv(GL_LIGHT0, GL_DIFFUSE, nullptr);
    glLightiv(GL_LIGHT0, GL_SPECULAR, nullptr);
    glMaterialfv(GL_FRONT, GL_AMBIENT, nullptr);
    glMaterialiv(GL_FRONT, GL_DIFFUSE, nullptr);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, nullptr);
    glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, nullptr);
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, nullptr);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, nullptr);
    GLfloat diffuse[4], specular[4], ambient[4], model[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glGetLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, model);
    return errorIs(GL_NO_ERROR) && diffuse[0] == 1.0f && specular[0] == 1.0f &&
           ambient[0] == 0.2f && model[0] == 0.2f;
  });
}

TEST(GlEntryPoints, NullVectorsOfTheCurrentAttributesAreIgnored) {
  expectSurvives([] {
    glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
    glColor3fv(nullptr);
    glColor4ubv(nullptr);
    glNormal3fv(nullptr);
    glTexCoord2fv(nullptr);
    glBegin(GL_POINTS);
    glVertex3fv(nullptr);
    glVertex4dv(nullptr);
    glEnd();
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    return errorIs(GL_NO_ERROR) && c[0] == 0.5f;
  });
}

// The getters check their arguments as always and write nothing to NULL.
TEST(GlEntryPoints, NullResultArraysAreValidatedAndGetNothing) {
  expectSurvives([] {
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, nullptr);
    glGetLightiv(GL_LIGHT0, GL_POSITION, nullptr);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, nullptr);
    glGetMaterialiv(GL_BACK, GL_EMISSION, nullptr);
    glGetFloatv(GL_MODELVIEW_MATRIX, nullptr);
    glGetIntegerv(GL_VIEWPORT, nullptr);
    const bool valid = errorIs(GL_NO_ERROR);
    glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, nullptr);
    const bool badLight = errorIs(GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, nullptr);
    const bool badFace = errorIs(GL_INVALID_ENUM);
    glGetBooleanv(0xFFFF, nullptr);
    return valid && badLight && badFace && errorIs(GL_INVALID_ENUM);
  });
}

// glDeleteLists visits the lists in the range that exist: 2^31 names took minutes.
TEST(GlEntryPoints, DeleteListsIsBoundedByTheListsThereAre) {
  expectSurvives([] {
    alarm(1);  // SIGALRM kills the child (2^31 names took 6.6 s): the test fails
    const GLuint first = glGenLists(3);
    glDeleteLists(first + 1, INT_MAX);
    return errorIs(GL_NO_ERROR) && glIsList(first) == GL_TRUE && glIsList(first + 1) == GL_FALSE &&
           glIsList(first + 2) == GL_FALSE;
  });
}

}  // namespace
}  // namespace lightlab::gl
