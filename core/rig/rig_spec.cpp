#include "rig/rig_spec.h"

#include <QStringList>

namespace finlab {

QString RigSpec::parse(const QString& text, RigSpec* out)
{
    RigSpec spec;
    const QString trimmed = text.trimmed();
    if (trimmed == QLatin1String("sim")) {
        *out = spec;
        return {};
    }
    spec.simulated = false;
    for (const QString& part : trimmed.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const int colon = part.indexOf(QLatin1Char(':'));
        if (colon <= 0 || colon == part.size() - 1)
            return QStringLiteral("--rig: '%1' is not DEVICE:ADDRESS (devices: ft300, servo, ur5)").arg(part);
        const QString device = part.left(colon);
        const QString address = part.mid(colon + 1);
        if (device == QLatin1String("ft300")) {
            spec.ft300_port = address;
        } else if (device == QLatin1String("servo")) {
            spec.servo_port = address;
        } else if (device == QLatin1String("ur5")) {
            const int port_colon = address.lastIndexOf(QLatin1Char(':'));
            spec.ur5_host = address;
            if (port_colon > 0) {
                bool ok = false;
                const uint port = address.mid(port_colon + 1).toUInt(&ok);
                if (!ok || port == 0 || port > 65535)
                    return QStringLiteral("--rig: '%1' has no valid port after the host").arg(part);
                spec.ur5_host = address.left(port_colon);
                spec.ur5_port = static_cast<quint16>(port);
            }
        } else {
            return QStringLiteral("--rig: unknown device '%1' (use sim, or ft300:PORT[,servo:PORT][,ur5:HOST])").arg(device);
        }
    }
    if (spec.ft300_port.isEmpty())
        return QStringLiteral("--rig: a hardware rig needs ft300:PORT (or use --rig sim)");
    if (!spec.ur5_host.isEmpty() && spec.servo_port.isEmpty())
        return QStringLiteral("--rig: ur5 towing needs the servo too (servo:PORT)");
    *out = spec;
    return {};
}

QString RigSpec::toString() const
{
    if (simulated)
        return QStringLiteral("sim");
    QStringList parts{QStringLiteral("ft300:") + ft300_port};
    if (!servo_port.isEmpty())
        parts << QStringLiteral("servo:") + servo_port;
    if (!ur5_host.isEmpty())
        parts << QStringLiteral("ur5:%1:%2").arg(ur5_host).arg(ur5_port);
    return parts.join(QLatin1Char(','));
}

}  // namespace finlab
