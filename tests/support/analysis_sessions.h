#pragma once
// What the analysis tests share: the JSON a command wrote, compared to the last digits with what
// a panel shows, and a RigSession that connects the simulated rig.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QtGlobal>
#include <algorithm>
#include <cmath>
#include <memory>

#include "rig/sim/sim_rig.h"
#include "session/rig_session.h"

namespace finlab::testing {

// The JSON object a command wrote; a missing file ends the test (it is the command's output).
inline QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(path));
    return QJsonDocument::fromJson(f.readAll()).object();
}

// Equal but for the last bits: the same figure computed by the command and by the panel.
inline bool close(double a, double b)
{
    return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

// A RigSession factory that connects the simulated rig with the session's configuration.
inline RigFactory simFactory()
{
    return [](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
        return std::make_unique<SimRig>(sim);
    };
}

}  // namespace finlab::testing
