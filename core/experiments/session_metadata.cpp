#include "experiments/session_metadata.h"

#include <QDateTime>

#include "finlab_version.h"

namespace finlab {

QJsonObject rigOptionsRecord(const QString& rig_spec, const QString& fin, quint64 seed, const ForceMapping& mapping,
                             double speed_limit_deg_hz)
{
    return {{"rig", rig_spec},
            {"fin", fin},
            {"seed", QString::number(seed)},
            {"bar_length_m", mapping.bar_length_m},
            {"force_source", ForceMapping::sourceName(mapping.source)},
            {"speed_limit_deg_Hz", speed_limit_deg_hz}};
}

QJsonObject rigOptionsRecord(const RigSpec& spec, const QJsonObject& rig_metadata, const ForceMapping& mapping,
                             const RigLimits& limits)
{
    bool ok = false;
    quint64 seed = rig_metadata.value("seed").toString().toULongLong(&ok);
    if (!ok)
        seed = 1;  // hardware rigs have no seed; the CLI's default
    return rigOptionsRecord(spec.toString(), rig_metadata.value("fin").toString(), seed, mapping,
                            limits.speed_limit_deg_hz);
}

QJsonObject sweepSessionMetadata(const QJsonObject& rig_metadata, const QJsonObject& rig_options,
                                 const SweepPlan& plan, double tare_s)
{
    return {{"software", QStringLiteral("FinLab %1").arg(FINLAB_VERSION)},
            {"rig", rig_metadata},
            {"fin", rig_options.value("fin")},
            {"seed", rig_options.value("seed")},
            {"rig_options", rig_options},
            {"plan", plan.toJson()},
            {"tare_s", tare_s}};
}

QJsonObject profileSessionMetadata(const QString& command, const QJsonObject& rig_metadata,
                                   const QJsonObject& rig_options, const QJsonObject& parameters, double tare_s)
{
    return {{"software", QStringLiteral("FinLab %1").arg(FINLAB_VERSION)},
            {"command", command},
            {"rig", rig_metadata},
            {"fin", rig_options.value("fin")},
            {"seed", rig_options.value("seed")},
            {"rig_options", rig_options},
            {"parameters", parameters},
            {"tare_s", tare_s},
            {"started_utc", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
}

}  // namespace finlab
