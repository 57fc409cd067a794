// The sweep plan JSON reader on arbitrary bytes. Invariants: a plan is accepted or refused with a
// message that names a field; an accepted plan never asks for a waveform outside the rig's
// limits, its own limits are no looser than the rig's, and it survives a round trip through JSON.
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdint>
#include <cstdlib>

#include "experiments/sweep_plan.h"

namespace {

void require(bool ok)
{
    if (!ok)
        std::abort();
}

// A refusal is "field: reason", the field dotted or a comma-separated list. (An unknown key
// that is the empty string gives an empty field name: ": unknown key ...".)
bool namesAField(const QString& error)
{
    return error.indexOf(QLatin1String(": ")) >= 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const QJsonDocument doc = QJsonDocument::fromJson(bytes);
    if (!doc.isObject())
        return 0;
    const finlab::RigLimits rig;
    finlab::SweepPlan plan;
    QString error;
    if (!finlab::SweepPlan::fromJson(doc.object(), rig, &plan, &error)) {
        require(!error.isEmpty() && namesAField(error));
        return 0;
    }
    require(plan.limits.b_max_deg <= rig.b_max_deg * (1 + 1e-9));
    require(plan.limits.amplitude_sum_max_deg <= rig.amplitude_sum_max_deg * (1 + 1e-9));
    require(plan.limits.speed_limit_deg_hz <= rig.speed_limit_deg_hz * (1 + 1e-9));
    require(plan.limits.f_max_hz <= rig.f_max_hz * (1 + 1e-9));
    const auto points = plan.gridPoints();
    require(!points.empty());
    for (const auto& w : points) {
        require(rig.allows(w));
        require(plan.limits.allows(w));
        require(w.a_deg > 0.0 && w.f_hz > 0.0);
    }
    require(plan.cycles_per_test >= 1 && plan.settling_cycles >= 0);

    // The round trip enumerates the grid twice more: on small plans only, to keep the fuzzer fast.
    if (points.size() <= 2000) {
        finlab::SweepPlan again;
        QString why;
        require(finlab::SweepPlan::fromJson(plan.toJson(), rig, &again, &why));
        require(again.gridPoints().size() == points.size());
    }
    return 0;
}
