#include "session/fin_note.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace finlab {

namespace {
QString notePath(const QString& dir) { return QDir(dir).filePath(QStringLiteral("fin_note.json")); }
}  // namespace

bool FinNote::read(const QString& dir, FinNote* out, QString* error)
{
    *out = FinNote{};
    QFile f(notePath(dir));
    if (!f.exists())
        return true;
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open (%2)").arg(f.fileName(), f.errorString());
        return false;
    }
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    const QJsonObject o = doc.object();
    const QJsonValue swims = o.value("swims");
    if (!doc.isObject() || !(swims.isBool() || swims.isNull() || swims.isUndefined()) || !(o.value("note").isString() || o.value("note").isUndefined())) {
        *error = QStringLiteral("%1: expected {\"swims\": true|false|null, \"note\": \"...\"}").arg(f.fileName());
        return false;
    }
    if (swims.isBool())
        out->swims = swims.toBool();
    out->note = o.value("note").toString();
    return true;
}

bool FinNote::write(const QString& dir, QString* error) const
{
    const QJsonObject o{{"swims", swims ? QJsonValue(*swims) : QJsonValue(QJsonValue::Null)}, {"note", note}};
    QSaveFile f(notePath(dir));
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson()) < 0 || !f.commit()) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(f.fileName(), f.errorString());
        return false;
    }
    return true;
}

}  // namespace finlab
