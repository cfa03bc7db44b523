// SPDX-License-Identifier: GPL-3.0-or-later
// GCC 12's AVX-512 intrinsics (min, max, conversions) start from an undefined
// register and raise -Wmaybe-uninitialized; these bracket the AVX-512 kernels to
// silence it. Clang, which builds the sanitized tree, does not know the warning.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#define MESHQA_AVX512_WARNINGS_OFF \
  _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
#define MESHQA_AVX512_WARNINGS_ON _Pragma("GCC diagnostic pop")
#else
#define MESHQA_AVX512_WARNINGS_OFF
#define MESHQA_AVX512_WARNINGS_ON
#endif
