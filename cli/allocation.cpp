// SPDX-License-Identifier: GPL-3.0-or-later
// The global allocation functions of the meshqa program: malloc and free, with
// every block of 4 MiB and more marked for huge pages (see meshqa/heap.h). Large
// meshes live in a few such blocks, and where transparent huge pages are left to
// madvise, as on Debian, faulting them in 4 KiB pages cost a quarter of loading a
// ten-million-face mesh.
#include <cstdlib>
#include <new>

#include "meshqa/heap.h"

namespace {

constexpr std::size_t kAdviseFrom = std::size_t{4} << 20;

void* allocate(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  if (size >= kAdviseFrom) meshqa::advise_huge_pages(p, size);
  return p;
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
