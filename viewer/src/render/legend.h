// SPDX-License-Identifier: GPL-3.0-or-later
// The colour-bar legend of a scalar field: metric name, map name, unit, the shown
// range, and the histogram of the values.
#pragma once

#include <QByteArray>
#include <QImage>
#include <QRect>
#include <QString>
#include <memory>
#include <vector>

#include "document/scalar_field.h"
#include "meshqa/colormap.h"

class QPainter;

namespace meshqa::viewer {

// The range a pane draws a field with. Under a log scale the low end is the
// smallest positive value when the range reaches zero or below (log needs a
// positive range; no positive value: linear after all).
struct ShownScale {
  ValueRange range;
  bool log = false;
  OutsideCounts outside;  // finite values below and above the range: drawn in the end colours
};
ShownScale shown_scale(const ScalarField& field, const ValueRange& range, bool log);

// Everything the legend shows, in full, for its tooltip.
QString legend_text(const ScalarField& field, const ShownScale& scale);

// Where the legend goes in a pane of that size: along the right side, or along
// the bottom of a narrow pane.
QRect legend_rect(const QSize& pane);

// Draws the legend: title, colour bar with the histogram beside it, the end and
// middle values of the shown range, and how many values lie outside it. A box
// wider than high gets a horizontal bar.
void draw_legend(QPainter& painter, const QRect& area, const ScalarField& field, const ShownScale& scale,
                 ColormapId colormap, bool reversed);

// The legend alone, for a figure: a PDF (vector: text and bar stay sharp at any
// size) or a picture at `scale` times its on-screen size.
QByteArray legend_pdf(const ScalarField& field, const ShownScale& scale, ColormapId colormap, bool reversed);
QImage legend_image(const ScalarField& field, const ShownScale& scale, ColormapId colormap, bool reversed,
                    qreal pixel_scale);

// Short text for a value in a legend or table: 4 significant digits.
QString short_number(double value);

}  // namespace meshqa::viewer
