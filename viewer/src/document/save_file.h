// SPDX-License-Identifier: GPL-3.0-or-later
// Every file the viewer writes besides meshes (sessions, tables, pictures) goes
// through here: to a temporary file that replaces the target only once complete,
// so a failed write never truncates what was there.
#pragma once

#include <QByteArray>
#include <QString>

class QImage;

namespace meshqa::viewer {

// Qt's PNG "quality": low values compress harder (screenshots go into docs).
constexpr int kPngQuality = 10;

// False with the reason in *error (when given) on failure.
bool save_file(const QString& file, const QByteArray& data, QString* error);
bool save_png(const QImage& image, const QString& file, QString* error);

}  // namespace meshqa::viewer
