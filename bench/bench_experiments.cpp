// adaptive_test_share: tests the adaptive design needs over the paper grid's, for the same
// findings (best regime within 5 % of the grid's force, same controllable frequency and band).
#include <cmath>

#include "bench_metric.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_result.h"
#include "experiments/sweep_runner.h"
#include "experiments/test_design.h"
#include "rig/acquisition.h"
#include "rig/sim/sim_rig.h"

namespace finlab::bench {

namespace {
SweepSummary runPreset(const QString& name, quint64 seed)
{
    SweepPlan plan;
    QString error;
    if (!SweepPlan::preset(name, RigLimits{}, &plan, &error))
        qFatal("%s", qPrintable(error));
    SimRigConfig config;
    config.seed = seed;
    SimRig rig(config);
    AcquisitionPipeline pipeline;
    AcquisitionLoop loop(rig, pipeline);
    rig.open(&error);
    loop.tare(2.0, &error);
    const auto design = makeDesign(plan);
    SweepRunner runner(rig, plan, *design, {});
    if (!runner.run(loop, &error))
        qFatal("sweep %s failed: %s", qPrintable(name), qPrintable(error));
    return analyseSweep(runner.results());
}
}  // namespace

std::vector<Metric> experimentMetrics(const BenchOptions& o)
{
    const SweepSummary adaptive = runPreset("adaptive", 1);
    Metric m;
    m.name = "adaptive_test_share";
    m.target = 0.10;
    m.at_least = false;
    m.unit = "tests";
    m.value = adaptive.tests;
    if (o.quick) {
        SweepPlan paper;
        QString error;
        SweepPlan::preset("paper", RigLimits{}, &paper, &error);
        m.baseline = static_cast<double>(paper.gridPoints().size());
        m.note = "quick: the paper grid's planned test count, findings not compared";
    } else {
        const SweepSummary grid = runPreset("paper", 1);
        m.baseline = grid.tests;
        const bool same_best = std::abs(adaptive.best.forward_N - grid.best.forward_N) <= 0.05 * grid.best.forward_N;
        const bool same_band = adaptive.controllable && grid.controllable
                               && std::abs(adaptive.controllable->f_hz - grid.controllable->f_hz) < 1e-9
                               && std::abs(adaptive.band_f_min_hz - grid.band_f_min_hz) < 1e-9
                               && std::abs(adaptive.band_f_max_hz - grid.band_f_max_hz) < 1e-9;
        m.note = QString("seed 1; best %1 N vs grid %2 N; same controllable band: %3")
                     .arg(adaptive.best.forward_N, 0, 'f', 4).arg(grid.best.forward_N, 0, 'f', 4)
                     .arg(same_band ? "yes" : "no");
        if (!same_best || !same_band)
            m.value = m.baseline;  // a design that misses the findings saves nothing
    }
    m.ratio = m.value / m.baseline;
    return {m};
}

}  // namespace finlab::bench
