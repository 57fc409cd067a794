#include "control/fopdt_plant.h"

#include <QJsonObject>
#include <cmath>

#include "io/json_file.h"

namespace finlab {

QString FopdtPlant::check() const
{
    if (!std::isfinite(K) || K == 0.0)
        return QStringLiteral("K = %1 must be a finite, non-zero gain").arg(K);
    // A fin's thrust answers within seconds: a time constant or a delay of hours is a wrong unit
    // or a broken fit, and its gains would be meaningless numbers (or overflow).
    constexpr double kLongest_s = 3600.0;
    if (!std::isfinite(tau_s) || tau_s <= 0.0 || tau_s > kLongest_s)
        return QStringLiteral("tau_s = %1 s must be greater than 0 and at most %2 s").arg(tau_s).arg(kLongest_s);
    if (!std::isfinite(L_s) || L_s < 0.0 || L_s > kLongest_s)
        return QStringLiteral("L_s = %1 s must be between 0 and %2 s").arg(L_s).arg(kLongest_s);
    return {};
}

bool FopdtPlant::readJson(const QString& path, FopdtPlant* out, QString* error)
{
    QJsonObject o;
    if (!loadJsonFile(path, &o, error))
        return false;
    const QString kind = o.value("kind").toString();
    if (kind != QLatin1String("fopdt")) {
        *error = QStringLiteral("%1: field \"kind\" is '%2', not 'fopdt' (give the output of finlab fit-step)")
                     .arg(path, o.contains("kind") ? kind : QStringLiteral("missing"));
        return false;
    }
    FopdtPlant m;
    for (auto [name, field] : {std::pair{"K", &m.K}, std::pair{"tau_s", &m.tau_s}, std::pair{"L_s", &m.L_s}}) {
        const QJsonValue v = o.value(QLatin1String(name));
        // JSON has no NaN or infinity: Qt reads them (or text) as non-numbers.
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            *error = QStringLiteral("%1: field \"%2\" is missing or not a finite number").arg(path, QLatin1String(name));
            return false;
        }
        *field = v.toDouble();
    }
    m.fit_percent = o.value("fit_percent").toDouble(-1.0);
    const QString why = m.check();
    if (!why.isEmpty()) {
        *error = path + ": " + why;
        return false;
    }
    *out = m;
    return true;
}

}  // namespace finlab
