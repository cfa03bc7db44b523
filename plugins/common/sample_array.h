// SPDX-License-Identifier: GPL-3.0-or-later
// Arrays that vector kernels grow ahead of their stores: resize() leaves the new
// elements unwritten, so growing costs no pass over memory that is about to be
// overwritten.
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace meshqa {

// An allocator whose resize() leaves new elements unwritten (default-initialised);
// resize(n, value) and assign still write.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <class U>
  explicit UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

using SampleArray = std::vector<double, UninitialisedAllocator<double>>;

using IndexArray = std::vector<std::uint32_t, UninitialisedAllocator<std::uint32_t>>;

}  // namespace meshqa
