// SPDX-License-Identifier: GPL-3.0-or-later
// (|λa| + |λb|) / 2 for the two eigenvalues of largest magnitude of many symmetric
// 3×3 tensors, eight at a time in vector lanes: the value MSDM and MSDM2 read from
// each vertex's curvature tensor. The closed-form eigenvalues (an arc cosine, a
// cosine and a sine per tensor, through Eigen) were a tenth of an MSDM2 run.
//
// Each tensor's most isolated eigenvalue is found without trigonometry: with
// B = T − (tr T / 3) I, p² = tr B² / 6 and r = det B / (2p³) = cos 3φ, that
// eigenvalue is tr T / 3 ± 2p cos φ (the sign of r), and cos φ ∈ [cos π/6, 1] is the
// largest root of 4c³ − 3c = |r|, which Newton's method reaches from c = 1 without
// ever meeting a flat slope. Newton's method on the characteristic polynomial
// polishes it, and the other two eigenvalues come from the exact 2×2 problem in the
// plane orthogonal to its eigenvector: the closed form alone loses up to ~1e-9 of
// relative accuracy near double roots (umbilics, creases).
//
// In its own translation unit, compiled without contracted multiply-adds (see
// CMakeLists.txt): the lanes and the scalar code perform the same IEEE operations in
// the same order, so a metric's value does not depend on the processor.
#pragma once

#include <cstddef>

namespace meshqa {

// n symmetric tensors, one array per entry of the upper triangle.
struct SymmetricTensors {
  const double *xx, *xy, *xz, *yy, *yz, *zz;
  std::size_t n;
};

// Which code computes: AVX-512 lanes where the processor has them, or the scalar
// code (the same bits; tests compare them).
enum class PrincipalKernel { Widest, Scalar };

// out[i] = (|λa| + |λb|) / 2 of tensor i; NaN or ∞ where an entry is not finite.
void mean_absolute_principals(const SymmetricTensors& tensors, double* out,
                              PrincipalKernel kernel = PrincipalKernel::Widest);

// The same for one tensor.
double mean_absolute_principal(double xx, double xy, double xz, double yy, double yz, double zz);

}  // namespace meshqa
