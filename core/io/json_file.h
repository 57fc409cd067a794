#pragma once
// Whole-file JSON (fitted models, sweep plans, session metadata and summaries, tuning and
// tracking results): written through QSaveFile (a crash leaves the old file, never half a new
// one), read with the file named in every message.
#include <QJsonObject>
#include <QString>

namespace finlab {

bool saveJsonFile(const QString& path, const QJsonObject& o, QString* error);
bool loadJsonFile(const QString& path, QJsonObject* o, QString* error);

}  // namespace finlab
