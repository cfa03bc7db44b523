// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

#include "meshqa/export.h"

namespace meshqa {

// Sets the process heap up for allocation-heavy metric runs (see heap.cpp). The CLI
// calls it first in main; the Python module when it is imported, unless the
// environment variable MESHQA_KEEP_MALLOC is set.
MESHQA_CORE_EXPORT void prepare_heap();

// Asks the kernel to back the whole 2 MiB pages inside [block, block + size) with
// huge pages (madvise MADV_HUGEPAGE); a hint only, which changes no contents. The
// CLI's operator new gives it every block of 4 MiB and more: the arrays over the
// heap's 32 MiB threshold are mapped on their own, outside the marked stretch.
MESHQA_CORE_EXPORT void advise_huge_pages(void* block, std::size_t size);

}  // namespace meshqa
