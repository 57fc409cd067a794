#include "rig_options.h"

#include "command_line.h"
#include "devices/hardware_rig.h"
#include "rig/sim/fin_preset.h"
#include "rig/sim/sim_rig.h"

namespace finlab::cli {

void RigOptions::addTo(QCommandLineParser& p)
{
    p.addOption({"rig", "The rig: sim (default), or ft300:PORT[,servo:PORT][,ur5:HOST].", "RIG", "sim"});
    p.addOption({"fin", "Simulated fin preset: " + finPresetNames().join(", ") + ".", "NAME",
                 defaultFinPreset().name});
    p.addOption({"seed", "Simulator seed (default 1).", "N"});
    p.addOption({"bar-length", "Distance from the sensor origin to the tail's force, in m (default 0.15).", "M"});
    p.addOption({"force-source", "Map forces from the torque channels (default, as the paper) or the force channels.",
                 "torque|force"});
    p.addOption({"speed-limit", "Servo speed limit a*f in deg*Hz (default 84).", "DEG_HZ"});
}

QString RigOptions::readFrom(const QCommandLineParser& p)
{
    QString message = RigSpec::parse(p.value("rig"), &spec);
    if (!message.isEmpty())
        return message;
    fin = p.value("fin");
    if (!findFinPreset(fin))
        return QStringLiteral("--fin: unknown preset '%1' (one of: %2)").arg(fin, finPresetNames().join(", "));
    qint64 s = 1;
    if (!integerOption(p, "seed", &s, &message))
        return message;
    if (s < 0)
        return QStringLiteral("--seed: must not be negative");
    seed = static_cast<quint64>(s);
    if (!numberOption(p, "bar-length", &mapping.bar_length_m, &message))
        return message;
    if (mapping.bar_length_m <= 0.0 || mapping.bar_length_m > 2.0)
        return QStringLiteral("--bar-length: %1 m is outside (0, 2] m").arg(mapping.bar_length_m);
    if (p.isSet("force-source") && !ForceMapping::parseSource(p.value("force-source"), &mapping.source))
        return QStringLiteral("--force-source: '%1' is neither torque nor force").arg(p.value("force-source"));
    if (!numberOption(p, "speed-limit", &speed_limit, &message))
        return message;
    if (speed_limit <= 0.0)
        return QStringLiteral("--speed-limit: must be greater than 0");
    // The servo firmware refuses a * f above its own limit (LP_SPEED_LIMIT_DEG_HZ, the default
    // here): on the hardware rig a looser host limit would pass the host's checks and tare, then
    // fail at the first flap.
    const double firmware_limit = RigLimits{}.speed_limit_deg_hz;
    if (!spec.simulated && spec.drivesTail() && speed_limit > firmware_limit)
        return QStringLiteral("--speed-limit: the servo firmware refuses a*f above %1 deg*Hz; give at most that").arg(firmware_limit);
    return {};
}

RigLimits RigOptions::limits() const
{
    RigLimits l;
    l.speed_limit_deg_hz = speed_limit;
    return l;
}

std::unique_ptr<Rig> RigOptions::makeRig(QString* error) const
{
    if (spec.simulated) {
        SimRigConfig config;
        config.fin = *findFinPreset(fin);
        config.seed = seed;
        config.speed = sim_speed;
        config.limits = limits();
        config.sensor.bar_length_m = mapping.bar_length_m;
        return std::make_unique<SimRig>(config);
    }
    (void)error;
    HardwareRigConfig config;
    config.spec = spec;
    config.limits = limits();
    config.bar_length_m = mapping.bar_length_m;
    return std::make_unique<HardwareRig>(config);
}

}  // namespace finlab::cli
