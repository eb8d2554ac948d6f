// The attribute stacks (GL 1.1 §6.1.12): glPushAttrib/glPopAttrib and glPushClientAttrib/
// glPopClientAttrib over the groups attrib.h lists, with Mesa 22.3's depths, errors and order of
// restoring (main/attrib.c); and glInterleavedArrays (GL 1.1 §2.8), which sets the client arrays
// as Mesa's main/varray.c does.
#include <cstdint>
#include <optional>
#include <utility>

#include "lightlab/gl/attrib.h"
#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {
// GL_ENABLE_BIT: every switch glEnable sets except the client arrays, which glEnable also takes
// (as Mesa's compatibility context does) but which are client state: glPushClientAttrib's.
bool inEnableGroup(const CapabilityEntry& e) {
  switch (e.cap) {
    case GL_VERTEX_ARRAY:
    case GL_NORMAL_ARRAY:
    case GL_COLOR_ARRAY:
    case GL_TEXTURE_COORD_ARRAY:
    case GL_INDEX_ARRAY:
    case GL_EDGE_FLAG_ARRAY:
      return false;
    default:
      return e.set != nullptr;
  }
}
}  // namespace

/// The parameters GL_TEXTURE_BIT saves of one texture object: a TextureObject with only the
/// parameters of LIGHTLAB_GL_TEXTURE_PARAMS set (no images).
struct SavedTextures {
  GLuint bound2D = 0, bound1D = 0;
  TextureObject named2D, named1D;      ///< the bound objects' parameters (when named)
  TextureObject default2D, default1D;  ///< the default objects' (name 0), saved always as Mesa
};

namespace {

TextureObject textureParams(const TextureObject& t) {
  TextureObject p;
#define LIGHTLAB_TEXPARAM(m) p.m = t.m;
  LIGHTLAB_GL_TEXTURE_PARAMS(LIGHTLAB_TEXPARAM)
#undef LIGHTLAB_TEXPARAM
  return p;
}

void setTextureParams(TextureObject& t, const TextureObject& p) {
#define LIGHTLAB_TEXPARAM(m) t.m = p.m;
  LIGHTLAB_GL_TEXTURE_PARAMS(LIGHTLAB_TEXPARAM)
#undef LIGHTLAB_TEXPARAM
  t.dirty = true;
}

}  // namespace

/// One glPushAttrib: the mask and, for each entry of LIGHTLAB_GL_ATTRIB_GROUPS whose group the
/// mask names, its value; the capabilities in the list's order.
struct AttribNode {
  // Helpers the list's PROP entries call.
  static SavedTextures saveTextures(Context& c) {
    SavedTextures s;
    s.bound2D = c.texturing_.bound;
    s.bound1D = c.texturing_.bound1D;
    auto& objects = c.shared_->textures;
    if (s.bound2D != 0) s.named2D = textureParams(objects[s.bound2D]);
    if (s.bound1D != 0) s.named1D = textureParams(objects[s.bound1D]);
    s.default2D = textureParams(objects[0]);
    s.default1D = textureParams(c.shared_->default1D);
    return s;
  }
  /// Mesa's pop_texture_group: the saved names bound again (a name deleted since comes back as
  /// a new object, as glBindTexture makes it), the saved parameters given to the objects now
  /// bound, then the default objects' parameters.
  static void restoreTextures(Context& c, const SavedTextures& s) {
    auto& objects = c.shared_->textures;
    const auto rebind = [&](GLenum target, GLuint name, const TextureObject& params) {
      (target == GL_TEXTURE_1D ? c.texturing_.bound1D : c.texturing_.bound) = name;
      if (name == 0) return;
      TextureObject& t = objects[name];
      if (t.target == 0) t.target = target;
      t.bound = true;
      setTextureParams(t, params);
    };
    rebind(GL_TEXTURE_2D, s.bound2D, s.named2D);
    rebind(GL_TEXTURE_1D, s.bound1D, s.named1D);
    setTextureParams(objects[0], s.default2D);
    setTextureParams(c.shared_->default1D, s.default1D);
  }
  static void setNormalize(Context& c, bool on, bool rescale) {
    (rescale ? c.transform_.rescaleNormal : c.transform_.normalize) = on;
    c.transform_.normalTransformDirty = true;
  }

  GLbitfield mask = 0;
#define LIGHTLAB_FIELD(bit, name, member) \
  std::optional<decltype([](Context& c) { return c.member; }(std::declval<Context&>()))> name;
#define LIGHTLAB_PROP(bit, name, get, set) \
  std::optional<decltype([](Context& c) { return get; }(std::declval<Context&>()))> name;
#define LIGHTLAB_CAP(bit, cap)
#define LIGHTLAB_CAPS(bit)
  LIGHTLAB_GL_ATTRIB_GROUPS(LIGHTLAB_FIELD, LIGHTLAB_PROP, LIGHTLAB_CAP, LIGHTLAB_CAPS)
#undef LIGHTLAB_FIELD
#undef LIGHTLAB_PROP
#undef LIGHTLAB_CAP
#undef LIGHTLAB_CAPS
  std::vector<std::pair<GLenum, bool>> caps;  ///< (capability, its state) in the list's order

  static bool capability(Context& c, GLenum cap) {
    const CapabilityEntry* e = Context::findCapability(cap);
    return e != nullptr && e->get(c, cap);
  }
  /// Mesa's TEST_AND_UPDATE: the setter runs only for a capability that changed.
  static void setCapability(Context& c, GLenum cap, bool on) {
    const CapabilityEntry* e = Context::findCapability(cap);
    if (e != nullptr && e->set != nullptr && e->get(c, cap) != on) e->set(c, cap, on);
  }

  static void push(Context& c, AttribNode& n, GLbitfield mask) {
    n.mask = mask;
#define LIGHTLAB_FIELD(bit, name, member) \
  if (mask & (bit)) n.name = c.member;
#define LIGHTLAB_PROP(bit, name, get, set) \
  if (mask & (bit)) n.name = get;
#define LIGHTLAB_CAP(bit, cap) \
  if (mask & (bit)) n.caps.emplace_back(cap, capability(c, cap));
#define LIGHTLAB_CAPS(bit)                                               \
  if (mask & (bit)) {                                                    \
    for (const CapabilityEntry& e : Context::capabilityTable()) {        \
      if (inEnableGroup(e)) n.caps.emplace_back(e.cap, e.get(c, e.cap)); \
    }                                                                    \
  }
    LIGHTLAB_GL_ATTRIB_GROUPS(LIGHTLAB_FIELD, LIGHTLAB_PROP, LIGHTLAB_CAP, LIGHTLAB_CAPS)
#undef LIGHTLAB_FIELD
#undef LIGHTLAB_PROP
#undef LIGHTLAB_CAP
#undef LIGHTLAB_CAPS
  }

  static void pop(Context& c, const AttribNode& n) {
    std::size_t k = 0;  // the next of n.caps: the pop reads them in the push's order
#define LIGHTLAB_FIELD(bit, name, member) \
  if (n.name) c.member = *n.name;
#define LIGHTLAB_PROP(bit, name, get, set) \
  if (n.name) {                            \
    const auto& v = *n.name;               \
    set;                                   \
  }
#define LIGHTLAB_CAP(bit, cap)               \
  if (n.mask & (bit)) {                      \
    setCapability(c, cap, n.caps[k].second); \
    ++k;                                     \
  }
#define LIGHTLAB_CAPS(bit)                                        \
  if (n.mask & (bit)) {                                           \
    for (const CapabilityEntry& e : Context::capabilityTable()) { \
      if (!inEnableGroup(e)) continue;                            \
      setCapability(c, e.cap, n.caps[k].second);                  \
      ++k;                                                        \
    }                                                             \
  }
    LIGHTLAB_GL_ATTRIB_GROUPS(LIGHTLAB_FIELD, LIGHTLAB_PROP, LIGHTLAB_CAP, LIGHTLAB_CAPS)
#undef LIGHTLAB_FIELD
#undef LIGHTLAB_PROP
#undef LIGHTLAB_CAP
#undef LIGHTLAB_CAPS
  }
};

/// One glPushClientAttrib, as AttribNode.
struct ClientAttribNode {
#define LIGHTLAB_FIELD(bit, name, member) \
  std::optional<decltype([](Context& c) { return c.member; }(std::declval<Context&>()))> name;
  LIGHTLAB_GL_CLIENT_ATTRIB_GROUPS(LIGHTLAB_FIELD)
#undef LIGHTLAB_FIELD

  static void push(Context& c, ClientAttribNode& n, GLbitfield mask) {
#define LIGHTLAB_FIELD(bit, name, member) \
  if (mask & (bit)) n.name = c.member;
    LIGHTLAB_GL_CLIENT_ATTRIB_GROUPS(LIGHTLAB_FIELD)
#undef LIGHTLAB_FIELD
  }
  static void pop(Context& c, const ClientAttribNode& n) {
#define LIGHTLAB_FIELD(bit, name, member) \
  if (n.name) c.member = *n.name;
    LIGHTLAB_GL_CLIENT_ATTRIB_GROUPS(LIGHTLAB_FIELD)
#undef LIGHTLAB_FIELD
  }
};

void Context::pushAttrib(GLbitfield mask) {
  if (refuses()) return;
  if (reject(attrib_.server.size() >= static_cast<std::size_t>(kMaxAttribStackDepth),
             GL_STACK_OVERFLOW))
    return;
  auto node = std::make_shared<AttribNode>();
  AttribNode::push(*this, *node, mask);
  attrib_.server.push_back(std::move(node));
}

void Context::popAttrib() {
  if (refuses()) return;
  if (reject(attrib_.server.empty(), GL_STACK_UNDERFLOW)) return;
  const std::shared_ptr<AttribNode> node = std::move(attrib_.server.back());
  attrib_.server.pop_back();
  AttribNode::pop(*this, *node);
}

void Context::pushClientAttrib(GLbitfield mask) {
  if (refuses()) return;
  if (reject(attrib_.client.size() >= static_cast<std::size_t>(kMaxClientAttribStackDepth),
             GL_STACK_OVERFLOW))
    return;
  auto node = std::make_shared<ClientAttribNode>();
  ClientAttribNode::push(*this, *node, mask);
  attrib_.client.push_back(std::move(node));
}

void Context::popClientAttrib() {
  if (refuses()) return;
  if (reject(attrib_.client.empty(), GL_STACK_UNDERFLOW)) return;
  const std::shared_ptr<ClientAttribNode> node = std::move(attrib_.client.back());
  attrib_.client.pop_back();
  ClientAttribNode::pop(*this, *node);
}

std::vector<QueryEntry> Context::attribQueries() {
  using C = const Context&;
  constexpr QueryValue::Kind kInt = QueryValue::Kind::Integer;
  return {
      {GL_ATTRIB_STACK_DEPTH, kInt, 1,
       [](C c, GLenum, double* v) { v[0] = static_cast<double>(c.attrib_.server.size()); }},
      {GL_CLIENT_ATTRIB_STACK_DEPTH, kInt, 1,
       [](C c, GLenum, double* v) { v[0] = static_cast<double>(c.attrib_.client.size()); }},
      {GL_MAX_ATTRIB_STACK_DEPTH, kInt, 1,
       [](C, GLenum, double* v) { v[0] = kMaxAttribStackDepth; }},
      {GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, kInt, 1,
       [](C, GLenum, double* v) { v[0] = kMaxClientAttribStackDepth; }},
  };
}

namespace {

/// One of glInterleavedArrays' formats (GL 1.1 table 2.5): which arrays it enables, their
/// components, the colour's type, the offsets in bytes and the stride when 0 is given — Mesa's
/// numbers, with c = 4 bytes for the four unsigned bytes of a colour.
struct InterleavedLayout {
  bool t = false, color = false, n = false;
  int tcomps = 0, ccomps = 0, vcomps = 0;
  GLenum ctype = GL_FLOAT;
  int coffset = 0, noffset = 0, voffset = 0;
  int stride = 0;
};

std::optional<InterleavedLayout> interleavedLayout(GLenum format) {
  constexpr int f = sizeof(GLfloat), c = 4;
  InterleavedLayout l;
  switch (format) {
    case GL_V2F:
      l.vcomps = 2, l.stride = 2 * f;
      break;
    case GL_V3F:
      l.vcomps = 3, l.stride = 3 * f;
      break;
    case GL_C4UB_V2F:
      l.color = true, l.ccomps = 4, l.vcomps = 2, l.ctype = GL_UNSIGNED_BYTE;
      l.voffset = c, l.stride = c + 2 * f;
      break;
    case GL_C4UB_V3F:
      l.color = true, l.ccomps = 4, l.vcomps = 3, l.ctype = GL_UNSIGNED_BYTE;
      l.voffset = c, l.stride = c + 3 * f;
      break;
    case GL_C3F_V3F:
      l.color = true, l.ccomps = 3, l.vcomps = 3;
      l.voffset = 3 * f, l.stride = 6 * f;
      break;
    case GL_N3F_V3F:
      l.n = true, l.vcomps = 3;
      l.voffset = 3 * f, l.stride = 6 * f;
      break;
    case GL_C4F_N3F_V3F:
      l.color = true, l.n = true, l.ccomps = 4, l.vcomps = 3;
      l.noffset = 4 * f, l.voffset = 7 * f, l.stride = 10 * f;
      break;
    case GL_T2F_V3F:
      l.t = true, l.tcomps = 2, l.vcomps = 3;
      l.voffset = 2 * f, l.stride = 5 * f;
      break;
    case GL_T4F_V4F:
      l.t = true, l.tcomps = 4, l.vcomps = 4;
      l.voffset = 4 * f, l.stride = 8 * f;
      break;
    case GL_T2F_C4UB_V3F:
      l.t = true, l.color = true, l.tcomps = 2, l.ccomps = 4, l.vcomps = 3;
      l.ctype = GL_UNSIGNED_BYTE;
      l.coffset = 2 * f, l.voffset = c + 2 * f, l.stride = c + 5 * f;
      break;
    case GL_T2F_C3F_V3F:
      l.t = true, l.color = true, l.tcomps = 2, l.ccomps = 3, l.vcomps = 3;
      l.coffset = 2 * f, l.voffset = 5 * f, l.stride = 8 * f;
      break;
    case GL_T2F_N3F_V3F:
      l.t = true, l.n = true, l.tcomps = 2, l.vcomps = 3;
      l.noffset = 2 * f, l.voffset = 5 * f, l.stride = 8 * f;
      break;
    case GL_T2F_C4F_N3F_V3F:
      l.t = true, l.color = true, l.n = true, l.tcomps = 2, l.ccomps = 4, l.vcomps = 3;
      l.coffset = 2 * f, l.noffset = 6 * f, l.voffset = 9 * f, l.stride = 12 * f;
      break;
    case GL_T4F_C4F_N3F_V4F:
      l.t = true, l.color = true, l.n = true, l.tcomps = 4, l.ccomps = 4, l.vcomps = 4;
      l.coffset = 4 * f, l.noffset = 8 * f, l.voffset = 11 * f, l.stride = 15 * f;
      break;
    default:
      return std::nullopt;
  }
  return l;
}

}  // namespace

void Context::interleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  if (refuses()) return;
  if (reject(stride < 0, GL_INVALID_VALUE)) return;
  const std::optional<InterleavedLayout> layout = interleavedLayout(format);
  if (reject(!layout, GL_INVALID_ENUM)) return;
  const InterleavedLayout& l = *layout;
  if (stride == 0) stride = l.stride;
  // The caller's address plus an offset, as an integer: Mesa adds the offsets to a null
  // pointer too (nothing is read here; the arrays are read at draw time).
  const auto at = [&](int offset) {
    return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(pointer) +
                                         static_cast<std::uintptr_t>(offset));
  };
  // Mesa disables the edge flag and index arrays too: where the context has them (their
  // capability rows), they go off.
  for (GLenum array :
       {static_cast<GLenum>(GL_EDGE_FLAG_ARRAY), static_cast<GLenum>(GL_INDEX_ARRAY)}) {
    if (findCapability(array) != nullptr) clientState(array, false);
  }
  clientState(GL_TEXTURE_COORD_ARRAY, l.t);
  if (l.t) texCoordPointer(l.tcomps, GL_FLOAT, stride, at(0));
  clientState(GL_COLOR_ARRAY, l.color);
  if (l.color) colorPointer(l.ccomps, l.ctype, stride, at(l.coffset));
  clientState(GL_NORMAL_ARRAY, l.n);
  if (l.n) normalPointer(GL_FLOAT, stride, at(l.noffset));
  clientState(GL_VERTEX_ARRAY, true);
  vertexPointer(l.vcomps, GL_FLOAT, stride, at(l.voffset));
}

}  // namespace lightlab::gl
