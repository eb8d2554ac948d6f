#pragma once
// Key events held back so that a slow frame sees every press.
//
// Dear ImGui 1.86 (Debian 12's) reads the keys as they are held at a frame's start: its GLFW
// backend sets io.KeysDown in the key callback, so a key pressed and released between two frames
// (a frame of a second under load, a quick tap) is never seen down, and Esc, F1, Enter or Tab do
// nothing. KeyEvents queues the callback's events and lets each key change at most once a frame,
// in the order they came: what ImGui 1.87's input queue does ("trickling"), for 1.86.
#include <functional>
#include <vector>

namespace lightlab::studio {

class KeyEvents {
 public:
  struct Event {
    int key = 0, scancode = 0, action = 0, mods = 0;
  };
  /// Queues one event from GLFW's key callback (action: press, release or repeat).
  void push(const Event& e) { queue_.push_back(e); }
  /// Applies the events of this frame, in order, up to the first that would change a key a
  /// second time this frame: that one and those after it wait for the next frame (as does every
  /// event after it, so that the order between keys is kept). Repeats change nothing and pass.
  void deliver(const std::function<void(const Event&)>& apply);
  std::size_t pending() const { return queue_.size(); }

 private:
  std::vector<Event> queue_;
};

}  // namespace lightlab::studio
