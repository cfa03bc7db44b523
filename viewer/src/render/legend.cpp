// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/legend.h"

#include <QBuffer>
#include <QFontMetrics>
#include <QLinearGradient>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <limits>

namespace meshqa::viewer {
namespace {

QColor to_qcolor(const Rgb& c) { return QColor::fromRgbF(c.r, c.g, c.b); }

}  // namespace

QString short_number(double value) {
  if (std::isnan(value)) return QStringLiteral("nan");
  if (std::isinf(value)) return value > 0 ? QStringLiteral("∞") : QStringLiteral("−∞");
  return QString::number(value, 'g', 4);
}

ShownScale shown_scale(const ScalarField& field, const ValueRange& range, bool log) {
  ShownScale s{range, log, {}};
  if (log && s.range.lo <= 0) {
    double smallest = std::numeric_limits<double>::infinity();
    for (double v : field.values)
      if (std::isfinite(v) && v > 0 && v <= s.range.hi) smallest = std::min(smallest, v);
    if (std::isfinite(smallest))
      s.range.lo = smallest;
    else
      s.log = false;
  }
  s.outside = count_outside(field.values, s.range);
  return s;
}

namespace {

// "▼ 12 below", "▲ 30 above": only the sides that have values outside.
QStringList outside_notes(const OutsideCounts& outside) {
  QStringList notes;
  if (outside.below > 0) notes << QStringLiteral("▼ %L1 below").arg(outside.below);
  if (outside.above > 0) notes << QStringLiteral("▲ %L1 above").arg(outside.above);
  return notes;
}

}  // namespace

QString legend_text(const ScalarField& field, const ShownScale& scale) {
  QStringList lines{field.metric,
                    field.unit.isEmpty() ? field.name : QStringLiteral("%1 [%2]").arg(field.name, field.unit)};
  lines << QStringLiteral("Shown: %1 … %2%3")
               .arg(QString::fromStdString(format_number(scale.range.lo)),
                    QString::fromStdString(format_number(scale.range.hi)),
                    scale.log ? QStringLiteral(" (log scale)") : QString());
  lines << QStringLiteral("Values: %1 … %2 (finite min, max)")
               .arg(QString::fromStdString(format_number(field.range.lo)),
                    QString::fromStdString(format_number(field.range.hi)));
  if (const QStringList outside = outside_notes(scale.outside); !outside.isEmpty())
    lines << QStringLiteral("Outside the shown range (drawn in the end colours): %1")
                 .arg(outside.join(QStringLiteral(" · ")));
  return lines.join(QLatin1Char('\n'));
}

namespace {

constexpr int kExportWidth = 150, kExportHeight = 320;  // points, or pixels at scale 1

}  // namespace

QByteArray legend_pdf(const ScalarField& field, const ShownScale& scale, ColormapId colormap, bool reversed) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&buffer);
    pdf.setResolution(72);  // one unit is one point
    pdf.setPageSize(QPageSize(QSizeF(kExportWidth, kExportHeight), QPageSize::Point));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setCreator(QStringLiteral("meshqa-viewer"));
    pdf.setTitle(QStringLiteral("%1 · %2").arg(field.metric, field.name));
    QPainter painter(&pdf);
    draw_legend(painter, QRect(0, 0, kExportWidth, kExportHeight), field, scale, colormap, reversed);
  }
  return bytes;
}

QImage legend_image(const ScalarField& field, const ShownScale& scale, ColormapId colormap, bool reversed,
                    qreal pixel_scale) {
  QImage image(static_cast<int>(std::lround(kExportWidth * pixel_scale)),
               static_cast<int>(std::lround(kExportHeight * pixel_scale)), QImage::Format_ARGB32);
  image.setDevicePixelRatio(pixel_scale);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  draw_legend(painter, QRect(0, 0, kExportWidth, kExportHeight), field, scale, colormap, reversed);
  return image;
}

QRect legend_rect(const QSize& pane) {
  if (pane.width() < 480 && pane.height() > pane.width()) {
    const int width = std::min(pane.width() - 16, 300);
    return QRect((pane.width() - width) / 2, pane.height() - 128, width, 100);
  }
  const int width = std::clamp(pane.width() / 4, 104, 150);
  const int height = std::min(pane.height() - 60, std::max(170, pane.height() * 11 / 20));
  return QRect(pane.width() - width - 8, (pane.height() - height) / 2, width, height);
}

namespace {

// Title, map name, unit, then the scale's notes (log, values outside), one line
// each; returns the y below.
int draw_titles(QPainter& painter, const QRect& area, const ScalarField& field, const ShownScale& scale, int pad,
                bool one_line) {
  QFont font = painter.font();
  font.setPointSizeF(8);
  QFont bold = font;
  bold.setBold(true);
  const int text_width = area.width() - 2 * pad;
  int y = area.top() + pad;
  painter.setPen(QColor(20, 20, 28));
  // A line that does not fit wraps once (map names are long identifiers), then elides.
  auto line = [&](const QString& text, const QFont& f) {
    painter.setFont(f);
    const QFontMetrics m = painter.fontMetrics();  // of the device drawn on
    QString first = text, rest;
    // elidedText() keeps a few pixels more than horizontalAdvance() counts.
    const int room = text_width - 4;
    if (!one_line && m.horizontalAdvance(text) > room) {
      int fit = 1;
      while (fit < text.size() && m.horizontalAdvance(text.left(fit + 1)) <= room) ++fit;
      // At a word's end when there is one: "distance_to_" / "reference".
      const auto cut =
          std::max(text.lastIndexOf(QLatin1Char('_'), fit - 1), text.lastIndexOf(QLatin1Char(' '), fit - 1));
      if (cut > 0) fit = static_cast<int>(cut) + 1;
      first = text.left(fit);
      rest = text.mid(fit);
    }
    for (const QString& part : {first, rest}) {
      if (part.isEmpty()) continue;
      painter.drawText(QRect(area.left() + pad, y, text_width, m.height()), Qt::AlignLeft | Qt::AlignVCenter,
                       m.elidedText(part, Qt::ElideRight, text_width));
      y += m.height();
    }
  };
  const QString unit = field.unit.isEmpty() ? QString() : QStringLiteral("[%1]").arg(field.unit);
  QStringList notes = outside_notes(scale.outside);
  if (scale.log) notes.prepend(QStringLiteral("log scale"));
  if (one_line) {
    notes.prepend(QStringLiteral("%1 · %2 %3").arg(field.metric, field.name, unit));
    line(notes.join(QStringLiteral(" · ")), bold);
  } else {
    line(field.metric, bold);
    line(field.name, font);
    if (!unit.isEmpty()) line(unit, font);
    for (const QString& note : notes) line(note, font);
  }
  painter.setFont(font);
  return y;
}

// The bar runs along `bar`: upwards when vertical, rightwards when horizontal.
void draw_bar_and_labels(QPainter& painter, const QRectF& bar, const QRectF& histogram, bool vertical,
                         const ScalarField& field, const ShownScale& scale, ColormapId colormap, bool reversed) {
  const ValueRange& shown = scale.range;
  const QFontMetrics fm(painter.font());
  const QPointF from = vertical ? bar.bottomLeft() : bar.topLeft();
  const QPointF to = vertical ? bar.topLeft() : bar.topRight();
  QLinearGradient gradient(from, to);
  for (int i = 0; i <= 32; ++i) gradient.setColorAt(i / 32.0, to_qcolor(colormap_sample(colormap, i / 32.0, reversed)));
  painter.fillRect(bar, gradient);
  painter.setPen(QPen(QColor(40, 40, 48), 1));
  painter.drawRect(bar);

  const Histogram& h = field.histogram;
  const std::size_t peak = h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
  // Where a value falls on the bar, in [0, 1], as the shader maps it.
  auto position = [&](double v) {
    if (scale.log) {
      const double span = std::log(shown.hi) - std::log(shown.lo);
      return v > 0 && span > 0 ? std::clamp((std::log(v) - std::log(shown.lo)) / span, 0.0, 1.0) : 0.0;
    }
    const double span = shown.hi - shown.lo;
    return span > 0 ? std::clamp((v - shown.lo) / span, 0.0, 1.0) : 0.5;
  };
  auto at = [&](double v, double length) { return position(v) * length; };
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(60, 64, 76, 170));
  const double width = h.counts.empty() ? 0 : (h.max - h.min) / static_cast<double>(h.counts.size());
  for (std::size_t i = 0; peak > 0 && i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    const double lo = h.min + width * static_cast<double>(i);
    // Square root: a bin with 1% of the peak is still visible.
    const double share = std::sqrt(static_cast<double>(h.counts[i]) / static_cast<double>(peak));
    if (vertical) {
      const double y0 = histogram.bottom() - at(lo + width, histogram.height());
      const double y1 = histogram.bottom() - at(lo, histogram.height());
      const double len = histogram.width() * share;
      painter.drawRect(QRectF(histogram.right() - len, std::min(y0, y1 - 1), len, std::max(1.0, y1 - y0)));
    } else {
      const double x0 = histogram.left() + at(lo, histogram.width());
      const double x1 = histogram.left() + at(lo + width, histogram.width());
      const double len = histogram.height() * share;
      painter.drawRect(QRectF(x0, histogram.bottom() - len, std::max(1.0, x1 - x0), len));
    }
  }
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QColor(20, 20, 28));
  for (double t : {0.0, 0.5, 1.0}) {
    const double v = scale.log ? shown.lo * std::pow(shown.hi / shown.lo, t) : shown.lo + t * (shown.hi - shown.lo);
    const QString text = short_number(v);
    if (vertical) {
      const double y = bar.bottom() - t * bar.height();
      painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 3, y));
      painter.drawText(QRectF(bar.right() + 5, y - fm.height() / 2.0, 200, fm.height()),
                       Qt::AlignLeft | Qt::AlignVCenter, text);
    } else {
      const double x = bar.left() + t * bar.width();
      const double w = fm.horizontalAdvance(text);
      const double left = std::clamp(x - w / 2, bar.left() - 2, bar.right() - w + 2);
      painter.drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + 3));
      painter.drawText(QRectF(left, bar.bottom() + 3, w + 2, fm.height()), Qt::AlignLeft | Qt::AlignTop, text);
    }
  }
}

}  // namespace

void draw_legend(QPainter& painter, const QRect& area, const ScalarField& field, const ShownScale& scale,
                 ColormapId colormap, bool reversed) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  QPainterPath frame;
  frame.addRoundedRect(QRectF(area), 6, 6);
  painter.fillPath(frame, QColor(255, 255, 255, 170));
  const int pad = 7;
  const bool vertical = area.height() > area.width();
  const int y = draw_titles(painter, area, field, scale, pad, !vertical);
  const QFontMetrics fm(painter.font());
  if (vertical) {
    const int top = y + fm.height() / 2 + 4;
    const int bottom = area.bottom() - pad - fm.height() / 2;
    if (bottom - top >= 40) {
      const int label_width = fm.horizontalAdvance(QStringLiteral("−0.0000e-00"));
      const int bar_left = std::max(area.left() + pad + 20, area.right() - pad - label_width - 12 - 6);
      const QRectF bar(bar_left, top, 12, bottom - top);
      const QRectF histogram(area.left() + pad, top, bar.left() - area.left() - pad - 2, bar.height());
      draw_bar_and_labels(painter, bar, histogram, true, field, scale, colormap, reversed);
    }
  } else {
    const int bar_top = area.bottom() - pad - fm.height() - 3 - 10;
    const QRectF bar(area.left() + pad + 8, bar_top, area.width() - 2 * pad - 16, 10);
    const QRectF histogram(bar.left(), y + 2, bar.width(), bar_top - y - 4);
    if (histogram.height() >= 8) draw_bar_and_labels(painter, bar, histogram, false, field, scale, colormap, reversed);
  }
  painter.restore();
}

}  // namespace meshqa::viewer
