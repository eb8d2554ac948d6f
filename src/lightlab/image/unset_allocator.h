// UnsetAllocator: std::allocator, except that an element made without a value (vector::resize)
// is left default-initialized — unset, for a trivial type — instead of zeroed: for buffers each
// element of which is written before it is read (an Image's texels, the ray tracer's scratch).
#pragma once

#include <memory>
#include <new>
#include <utility>

namespace lightlab {

template <class T>
struct UnsetAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UnsetAllocator<U>;
  };
  UnsetAllocator() = default;
  template <class U>
  UnsetAllocator(const UnsetAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace lightlab
