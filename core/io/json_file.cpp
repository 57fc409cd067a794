#include "io/json_file.h"

#include <QFile>
#include <QJsonDocument>
#include <QSaveFile>

namespace finlab {

bool saveJsonFile(const QString& path, const QJsonObject& o, QString* error)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot open: %2").arg(path, f.errorString());
        return false;
    }
    f.write(QJsonDocument(o).toJson(QJsonDocument::Indented));
    if (!f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

bool loadJsonFile(const QString& path, QJsonObject* o, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open: %2").arg(path, f.errorString());
        return false;
    }
    const QByteArray text = f.readAll();
    if (text.trimmed().isEmpty()) {
        *error = QStringLiteral("%1: the file is empty").arg(path);
        return false;
    }
    QJsonParseError parse{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &parse);
    if (parse.error != QJsonParseError::NoError) {
        *error = QStringLiteral("%1: not a JSON object (%2 at offset %3)").arg(path, parse.errorString()).arg(parse.offset);
        return false;
    }
    if (!doc.isObject()) {
        *error = QStringLiteral("%1: not a JSON object (it holds an array)").arg(path);
        return false;
    }
    *o = doc.object();
    return true;
}

}  // namespace finlab
