// SPDX-License-Identifier: GPL-3.0-or-later
// e^x over arrays, several values at a time in vector lanes, for the Gaussian
// weights of the MSDM windows (libm's exp, one call per value, was an eighth of
// their time). In its own translation unit, compiled without contracted
// multiply-adds (see CMakeLists.txt), so that every instruction set computes the
// same bits: a metric's value does not depend on the processor it runs on.
#pragma once

#include <cstddef>

namespace meshqa {

// Which code computes: the widest vector unit of this processor (AVX-512, AVX2 or
// SSE2), or a narrower one where the processor has it (all give the same bits;
// tests compare them).
enum class ExpKernel { Widest, Avx2, Sse2, Scalar };

// y[i] = e^x[i] for i < n (y may be x): within 2 units in the last place of the
// correctly rounded value, e^0 = 1 exactly, +∞ above 709.78, 0 below −745.13, NaN
// for NaN.
void exp_lanes(const double* x, double* y, std::size_t n, ExpKernel kernel = ExpKernel::Widest);

// n points as coordinate arrays, around a centre, with the scale of their Gaussian.
struct GaussianPoints {
  const double* x;
  const double* y;
  const double* z;
  std::size_t n;
  double centre[3];
  double scale;  // 1 / (2σ²)
};

// w[i] = −‖p_i − centre‖² · scale, the distance squared as (dx² + dy²) + dz².
void gaussian_weight_exponents(const GaussianPoints& points, double* w);

// w[i] = e^(−‖p_i − centre‖² · scale): the exponents above, then exp_lanes, in one
// pass where the kernel allows (the same bits either way).
void gaussian_weights(const GaussianPoints& points, double* w, ExpKernel kernel = ExpKernel::Widest);

}  // namespace meshqa
