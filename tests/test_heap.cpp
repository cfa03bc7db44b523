// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "meshqa/heap.h"

namespace {

// The VmFlags of the mapping of /proc/self/smaps that holds `address`.
std::string flags_of_mapping(const void* address) {
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= at && at < end;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

// Checks that a large block comes from the stretch marked for huge pages (the "hg"
// flag), not that the kernel backs it with them: that depends on the machine.
TEST(CliHeap, LargeArraysLandInHugePageHeap) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer has an allocator of its own";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer has an allocator of its own";
#endif
#endif
  if (!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"))
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  meshqa::prepare_heap();
  // 8 MiB: an mmap of its own with glibc's defaults; carved from the prepared heap here.
  constexpr std::size_t size = 8u << 20;
  auto* block = static_cast<char*>(std::malloc(size));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, size);
  const std::string flags = flags_of_mapping(block + size / 2);
  std::free(block);
  if (flags.empty()) GTEST_SKIP() << "/proc/self/smaps lists no VmFlags here";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << "not marked for huge pages: " << flags;
}

}  // namespace
