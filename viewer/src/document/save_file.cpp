// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/save_file.h"

#include <QBuffer>
#include <QImage>
#include <QSaveFile>

namespace meshqa::viewer {

bool save_file(const QString& file, const QByteArray& data, QString* error) {
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly) || out.write(data) != data.size() || !out.commit()) {
    if (error) *error = out.errorString();
    return false;
  }
  return true;
}

bool save_png(const QImage& image, const QString& file, QString* error) {
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG", kPngQuality)) {
    if (error) *error = QStringLiteral("the picture cannot be encoded as PNG");
    return false;
  }
  return save_file(file, png, error);
}

}  // namespace meshqa::viewer
