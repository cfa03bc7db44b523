// SPDX-License-Identifier: GPL-3.0-or-later
// The x86 vector intrinsics where the compiler offers them: MESHQA_X86_KERNELS is
// defined then, and the AVX-512 kernels are bracketed by the warning switches of
// avx512_warnings.h.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#include "avx512_warnings.h"
#define MESHQA_X86_KERNELS 1
#endif
