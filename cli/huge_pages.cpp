// SPDX-License-Identifier: GPL-3.0-or-later
// The global allocation functions of the meshqa program: malloc and free, and for
// a block of several megabytes a request that the kernel back it with huge pages
// (madvise MADV_HUGEPAGE). Large meshes live in a few such blocks (the vertex,
// halfedge and face arrays, the search trees), and where transparent huge pages are
// left to madvise, as on Debian, faulting them in 4 KiB pages costs about a quarter
// of loading a ten-million-face mesh. Only a hint: the memory and its contents are
// the same either way.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kAdviseFrom = 2 * kHugePage;

void* allocate(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  if (size >= kAdviseFrom) {
    // The whole huge pages inside the block; the rest stays as it is.
    const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(p) & (kHugePage - 1);
    const std::size_t skip = misalignment == 0 ? 0 : kHugePage - misalignment;
    const std::size_t whole = (size - skip) & ~(kHugePage - 1);
    if (whole > 0) madvise(static_cast<char*>(p) + skip, whole, MADV_HUGEPAGE);
  }
  return p;
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
