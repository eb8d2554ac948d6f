// Display lists (GL 2.1 §5.4): compiling commands recorded by dispatch(), replaying them with
// GL's nesting limit, and list names shared through SharedObjects.
#include "lightlab/gl/context.h"

#include <cstdint>
#include <utility>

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
