// SPDX-License-Identifier: GPL-3.0-or-later
// A metric run allocates tens to hundreds of megabytes in large arrays (mesh
// properties, graphs, search trees), frees some and allocates again. With glibc's
// defaults each array over 128 KiB is a fresh mmap whose every 4 KiB page is
// faulted in on first write and unmapped on free; on a virtual machine a fault
// costs microseconds, and faults were a quarter of the time of `meshqa metric
// msdm2` on a 26k-vertex pair. Here arrays up to 32 MiB come from one heap shared
// by all threads (the hot loops do not allocate), and the first half gigabyte of
// that heap is marked for transparent huge pages, so a fault brings in 2 MiB.
// Measured on the armadillo f0.3 pair: 0.24 → 0.18 s on 2 threads, 0.40 → 0.31 s
// on one. Peak memory: 137 → 140 MB on a 104k-vertex pair, 1.42 → 1.39 GB on a
// 1.25M-vertex pair.
// Larger arrays are mapped on their own; the CLI marks those too (advise_huge_pages
// from its operator new). On a ten-million-face mesh, whose vertex, halfedge and
// face arrays are hundreds of megabytes each, that took loading from 6.0 to 3.6 s.
#include "meshqa/heap.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace meshqa {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr std::size_t kHugePage = 2 * kMiB;
constexpr std::size_t kHugeStretch = 512 * kMiB;  // address space; only what is touched is backed
constexpr int kGlibcDefaultTopPad = 128 * 1024;

// Grows the heap by about kHugeStretch in one step (with a top pad that large, the
// next sbrk takes it all) and marks the new part for huge pages; malloc carves
// later allocations out of it. If sbrk is refused (address-space or overcommit
// limits) glibc maps the block instead and nothing is marked: the defaults, slower.
// Where the kernel has no transparent huge pages the mark has no effect.
void reserve_huge_stretch() {
  void* start = sbrk(0);
  if (start == reinterpret_cast<void*>(-1)) return;  // NOLINT(performance-no-int-to-ptr): sbrk's error value
  mallopt(M_TOP_PAD, static_cast<int>(kHugeStretch));
  // More than the initial heap has free. Volatile: a malloc whose block is only
  // freed may be left out by the compiler.
  void* volatile block = std::malloc(16 * kMiB);
  void* end = sbrk(0);
  std::free(block);
  mallopt(M_TOP_PAD, kGlibcDefaultTopPad);
  const auto first = (reinterpret_cast<std::uintptr_t>(start) + kHugePage - 1) & ~(kHugePage - 1);
  const auto last = reinterpret_cast<std::uintptr_t>(end) & ~(kHugePage - 1);
  // NOLINTNEXTLINE(performance-no-int-to-ptr): madvise takes the page-aligned address we computed
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace

void prepare_heap() {
  // Worker threads would otherwise get arenas of their own, outside the stretch.
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(32 * kMiB));  // glibc's upper limit on 64-bit
  // The stretch stays: given back and grown again, the heap would lose its mark.
  // (Free memory above the threshold, at the top of the heap, is still given back.)
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * kHugeStretch));
  reserve_huge_stretch();
}

void advise_huge_pages(void* block, std::size_t size) {
  const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(block) & (kHugePage - 1);
  const std::size_t skip = misalignment == 0 ? 0 : kHugePage - misalignment;
  if (size <= skip) return;
  const std::size_t whole = (size - skip) & ~(kHugePage - 1);
  if (whole > 0) madvise(static_cast<char*>(block) + skip, whole, MADV_HUGEPAGE);
}

}  // namespace meshqa
