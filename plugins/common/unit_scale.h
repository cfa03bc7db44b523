// SPDX-License-Identifier: GPL-3.0-or-later
// Far from unit size a metric's arithmetic leaves the double range: at 1e300 a
// squared length is infinite, at 1e-300 an area is 0, and curvatures (1 / length²)
// go the other way. A metric whose value does not depend on the scale, or scales
// with it, can run on copies brought to unit size instead. Ordinary meshes are not
// copied: only a pair whose reference is larger than 1e40 or smaller than 1e-40.
#pragma once

#include <optional>
#include <utility>

#include "meshqa/mesh.h"
#include "meshqa/result.h"

namespace meshqa {

class Progress;

class UnitScale {
 public:
  UnitScale(const Mesh& reference, const Mesh& distorted);
  const Mesh& reference() const { return reference_ ? *reference_ : *original_reference_; }
  const Mesh& distorted() const { return distorted_ ? *distorted_ : *original_distorted_; }
  bool rescaled() const { return reference_.has_value(); }
  // Lengths of the originals = lengths of the copies × factor.
  double factor() const { return factor_; }
  // Multiplies the scalars and maps in "mesh units" back by the factor, and notes
  // the rescaling.
  void restore_lengths(MetricResult& result) const;
  void note(MetricResult& result) const;

 private:
  const Mesh* original_reference_;
  const Mesh* original_distorted_;
  std::optional<Mesh> reference_;
  std::optional<Mesh> distorted_;
  double factor_ = 1;
};

// A metric body run at unit scale. With kLengths its scalars and maps in "mesh
// units" are scaled back (Hausdorff, RMS); without, its value does not depend on
// the scale (MSDM2, DAME, ...).
template <bool kLengths, class Body>
auto at_unit_scale(Body body) {
  return [body](const Mesh& reference, const Mesh& distorted, const auto& params, Progress& progress) {
    const UnitScale unit(reference, distorted);
    MetricResult result = body(unit.reference(), unit.distorted(), params, progress);
    if (kLengths)
      unit.restore_lengths(result);
    else
      unit.note(result);
    return result;
  };
}

template <class Body>
auto scale_free(Body body) {
  return at_unit_scale<false>(std::move(body));
}

template <class Body>
auto scale_lengths(Body body) {
  return at_unit_scale<true>(std::move(body));
}

}  // namespace meshqa
