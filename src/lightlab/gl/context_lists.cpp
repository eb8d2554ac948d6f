// Display lists (GL 2.1 §5.4): compiling commands recorded by dispatch(), replaying them with
// GL's nesting limit, and list names shared through SharedObjects.
#include "lightlab/gl/context.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace lightlab::gl {

void Context::newList(GLuint list, GLenum mode) {
  if (refuses(lists_.compiling != 0, GL_INVALID_OPERATION)) return;
  if (reject(list == 0, GL_INVALID_VALUE)) return;
  if (reject(mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE, GL_INVALID_ENUM)) return;
  lists_.compiling = list;
  lists_.mode = mode;
  lists_.commands.clear();
}

void Context::endList() {
  if (refuses(lists_.compiling == 0, GL_INVALID_OPERATION)) return;
  // The list replaces any old one only now (GL 2.1 §5.4).
  shared_->lists[lists_.compiling] = std::move(lists_.commands);
  lists_.commands.clear();
  lists_.compiling = 0;
  lists_.mode = 0;
}

void Context::callList(GLuint list) {
  if (lists_.replayDepth >= kMaxListNesting) return;  // GL 2.1 §5.4: deeper calls are ignored
  auto it = shared_->lists.find(list);
  if (it == shared_->lists.end()) return;
  // Copy: a replayed glNewList/glEndList pair is impossible (neither is compiled), but a list
  // may be replaced by another context sharing the objects.
  const std::vector<Command> commands = it->second;
  // The depth comes back down even if a command throws (the entry point records the error).
  struct Replay {
    int& depth;
    explicit Replay(int& d) : depth(++d) {}
    ~Replay() { --depth; }
    Replay(const Replay&) = delete;
    Replay& operator=(const Replay&) = delete;
  } replay(lists_.replayDepth);
  for (const Command& c : commands) c(*this);
}

void Context::callLists(GLsizei n, GLenum type, const void* lists) {
  static constexpr std::array<GLenum, 10> kTypes = {
      GL_BYTE,         GL_UNSIGNED_BYTE, GL_SHORT,   GL_UNSIGNED_SHORT, GL_INT,
      GL_UNSIGNED_INT, GL_FLOAT,         GL_2_BYTES, GL_3_BYTES,        GL_4_BYTES};
  if (reject(n < 0, GL_INVALID_VALUE)) return;
  if (reject(std::find(kTypes.begin(), kTypes.end(), type) == kTypes.end(), GL_INVALID_ENUM)) {
    return;
  }
  if (n == 0 || lists == nullptr) return;
  // The names as offsets from the base, read now (a compiled glCallLists keeps them; the base is
  // the one in effect when it runs). Unsigned arithmetic: base + offset wraps as GL's GLuint sum.
  std::vector<GLuint> offsets(static_cast<std::size_t>(n));
  const auto* bytes = static_cast<const unsigned char*>(lists);
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    GLuint v = 0;
    switch (type) {
      case GL_BYTE:
        v = static_cast<GLuint>(static_cast<const GLbyte*>(lists)[i]);
        break;
      case GL_UNSIGNED_BYTE:
        v = bytes[i];
        break;
      case GL_SHORT:
        v = static_cast<GLuint>(static_cast<const GLshort*>(lists)[i]);
        break;
      case GL_UNSIGNED_SHORT:
        v = static_cast<const GLushort*>(lists)[i];
        break;
      case GL_INT:
        v = static_cast<GLuint>(static_cast<const GLint*>(lists)[i]);
        break;
      case GL_UNSIGNED_INT:
        v = static_cast<const GLuint*>(lists)[i];
        break;
      case GL_FLOAT: {
        // Truncated as GL's float-to-integer conversion; a NaN or a value past the 32-bit range
        // (which names no list) is clamped first, so the conversion is defined.
        const double x = static_cast<const GLfloat*>(lists)[i];
        v = static_cast<GLuint>(static_cast<std::int64_t>(
            std::isfinite(x) ? std::clamp(x, -2147483648.0, 4294967295.0) : 0.0));
        break;
      }
      default: {  // GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian unsigned bytes
        const std::size_t k = type == GL_2_BYTES ? 2 : type == GL_3_BYTES ? 3 : 4;
        for (std::size_t b = 0; b < k; ++b) v = (v << 8) | bytes[i * k + b];
        break;
      }
    }
    offsets[i] = v;
  }
  dispatch([offsets = std::move(offsets)](Context& c) {
    for (const GLuint offset : offsets) c.callList(c.lists_.base + offset);
  });
}

void Context::listBase(GLuint base) {
  if (refuses()) return;
  dispatch([base](Context& c) { c.lists_.base = base; });
}

GLuint Context::genLists(GLsizei range) {
  if (refuses(range < 0, GL_INVALID_VALUE)) return 0;
  if (range == 0) return 0;
  // The first run of `range` unused names; each becomes an empty list (as Mesa reserves them).
  GLuint base = 1;
  for (const auto& [name, commands] : shared_->lists) {
    if (name >= base + static_cast<GLuint>(range)) break;
    if (name >= base) base = name + 1;
  }
  for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) shared_->lists[base + k];
  return base;
}

void Context::deleteLists(GLuint list, GLsizei range) {
  if (refuses(range < 0, GL_INVALID_VALUE)) return;
  // The names in [list, list + range) that exist (bounded by the lists there are, not by range;
  // names past the largest GLuint do not exist).
  const std::uint64_t last = std::uint64_t{list} + static_cast<std::uint64_t>(range);
  auto& lists = shared_->lists;
  const auto from = lists.lower_bound(list);
  const auto to = last > 0xFFFFFFFFull ? lists.end() : lists.lower_bound(static_cast<GLuint>(last));
  lists.erase(from, to);
}

bool Context::isList(GLuint list) const {
  return list != 0 && shared_->lists.count(list) != 0;
}

}  // namespace lightlab::gl
