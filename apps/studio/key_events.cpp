#include "key_events.h"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace lightlab::studio {

void KeyEvents::deliver(const std::function<void(const Event&)>& apply) {
  std::vector<int> changed;  // the keys pressed or released this frame
  std::size_t n = 0;
  for (; n < queue_.size(); ++n) {
    const Event& e = queue_[n];
    if (e.action != GLFW_REPEAT) {
      if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) break;
      changed.push_back(e.key);
    }
    apply(e);
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace lightlab::studio
