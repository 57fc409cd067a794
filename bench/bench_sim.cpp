// sim_realtime_factor: simulated seconds per second of one core running SimRig in virtual time.
#include "bench_metric.h"
#include "rig/sim/sim_rig.h"

namespace finlab::bench {

std::vector<Metric> simulatorMetrics(const BenchOptions& o)
{
    const int samples = o.quick ? 10000 : 2000000;
    double best = 1e9;
    for (int round = 0; round < (o.quick ? 1 : 3); ++round) {
        SimRig rig;
        QString e;
        rig.open(&e);
        rig.setWaveform({60, 0, 1.4}, &e);
        std::vector<Sample> out;
        out.reserve(1);
        best = std::min(best, secondsOf([&] {
            for (int i = 0; i < samples; ++i) {
                out.clear();
                rig.read(out, 0, &e);
            }
            keep(out.back().wrench[0]);
        }));
    }
    Metric m;
    m.name = "sim_realtime_factor";
    m.value = samples / 100.0 / best;
    m.baseline = 1.0;
    m.ratio = m.value;
    m.target = 10000;
    m.unit = "simulated s per core s";
    m.note = "SimRig::read, one sample per call, noise on, 60 deg at 1.4 Hz";
    return {m};
}

}  // namespace finlab::bench
