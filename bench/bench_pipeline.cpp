// pipeline_vs_naive_window: our pipeline (tare, mapping, one-cycle means in O(1) per sample)
// against the paper's way, which gathers the last cycle's samples into a matrix and averages it
// at every sample.
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include "bench_metric.h"
#include "rig/per_sample_loop.h"
#include "rig/pipeline.h"

namespace finlab::bench {

namespace {

std::vector<Sample> flappingSamples(std::size_t n, double f)
{
    std::vector<Sample> v(n);
    for (std::size_t k = 0; k < n; ++k) {
        Sample& s = v[k];
        s.t_s = k * 0.01;
        s.phase_cycles = f * s.t_s;
        s.waveform = {60, 0, f};
        const double ph = 2 * std::numbers::pi * s.phase_cycles;
        s.wrench = {0.5, 0.1, -2.0, 0.15 * std::sin(ph), -0.15 * (0.5 + 0.3 * std::cos(2 * ph)), 0.01};
    }
    return v;
}

// The paper's script (its Appendix 1, slave process): n_cycle from the stream rate, the last
// n_cycle tared rows of all six channels kept in a matrix updated with the newest row, then the
// mean of each column recomputed at every sample (tare and mapping as ours).
class NaiveWindowPipeline {
public:
    NaiveWindowPipeline(double rate, ForceMapping m, TareOffsets t) : rate_(rate), mapping_(m), tare_(t) {}
    ProcessedSample process(const Sample& s)
    {
        ProcessedSample p;
        p.raw = s;
        const Wrench w = tare_.apply(s.wrench);
        p.forward_N = mapping_.forward(w);
        p.lateral_N = mapping_.lateral(w);
        history_.push_back(w);
        const std::size_t n = static_cast<std::size_t>(std::lround(rate_ / s.waveform.f_hz));
        if (history_.size() > n) history_.pop_front();
        if (history_.size() == n) {
            std::vector<Wrench> matrix(history_.end() - n, history_.end());
            // Column sums, then one division per column, as numpy's mean does: dividing every
            // element first would cost 426 divisions per sample and flatter our ratio ~3x.
            Wrench mean{};
            for (const Wrench& row : matrix)
                for (int c = 0; c < 6; ++c) mean[c] += row[c];
            for (int c = 0; c < 6; ++c) mean[c] /= static_cast<double>(n);
            p.forward_cycle_N = mapping_.forward(mean);
            p.lateral_cycle_N = mapping_.lateral(mean);
        }
        return p;
    }

private:
    double rate_;
    ForceMapping mapping_;
    TareOffsets tare_;
    std::deque<Wrench> history_;
};

// `repeats` replays of the block, shifted in time between replays (in place, like a read's
// buffer that the rig refills, rather than copying every sample on the way), each sample through
// the pipeline.
template <class Pipeline>
[[gnu::always_inline]] inline void replay(Pipeline& pipeline, const std::vector<Sample>& block0, int repeats,
                                          double shift_s, double shift_cycles)
{
    std::vector<Sample> block = block0;
    double acc = 0;
    for (int r = 0; r < repeats; ++r) {
        if (r > 0)
            for (Sample& s : block) {
                s.t_s += shift_s;
                s.phase_cycles += shift_cycles;
            }
        for (const Sample& s : block) {
            const ProcessedSample p = pipeline.process(s);
            acc += std::isnan(p.forward_cycle_N) ? p.forward_N : p.forward_cycle_N + p.lateral_cycle_N;
        }
    }
    keep(acc);
}

// Each replay is a function apart from the pipeline's owner and reaches the pipeline through a
// reference, as the acquisition loop does (AcquisitionLoop holds its thread's pipeline by
// reference). Ours is compiled as the acquisition loop is (FINLAB_PER_SAMPLE_LOOP: an AVX2 copy
// where the processor has it). The paper's way is compiled once, for the baseline x86-64: its
// AVX2 copy measured 4-6 % slower (docs/BENCHMARKS.md, tenth round), so this is the choice that
// favours it.
FINLAB_PER_SAMPLE_LOOP void replayOurs(AcquisitionPipeline& pipeline, const std::vector<Sample>& block, int repeats,
                                       double shift_s, double shift_cycles)
{
    replay(pipeline, block, repeats, shift_s, shift_cycles);
}
[[gnu::noinline]] void replayNaive(NaiveWindowPipeline& pipeline, const std::vector<Sample>& block, int repeats,
                                   double shift_s, double shift_cycles)
{
    replay(pipeline, block, repeats, shift_s, shift_cycles);
}

}  // namespace

std::vector<Metric> pipelineMetrics(const BenchOptions& o)
{
    // 50 s of samples (fits in cache) replayed with shifted times: the figure is the pipeline's
    // cost, not the memory bandwidth of streaming a large array.
    const std::vector<Sample> block = flappingSamples(5000, 1.4);
    const int repeats = o.quick ? 4 : 400;
    const std::size_t n = block.size() * repeats;
    const double shift_s = 50.0, shift_cycles = 70.0;  // 50 s at 1.4 Hz
    TareOffsets tare;
    tare.valid = true;
    tare.offset = {0.1, 0.1, -2, 0.01, 0.01, 0};
    auto ours = [&] {
        AcquisitionPipeline p({}, tare);
        replayOurs(p, block, repeats, shift_s, shift_cycles);
    };
    auto naive = [&] {
        NaiveWindowPipeline p(100.0, {}, tare);
        replayNaive(p, block, repeats, shift_s, shift_cycles);
    };
    const auto [t_naive, t_ours] = medianPair(naive, ours, o.quick ? 1 : 5);
    Metric m;
    m.name = "pipeline_vs_naive_window";
    m.value = t_ours / n * 1e9;
    m.baseline = t_naive / n * 1e9;
    m.ratio = t_naive / t_ours;
    m.target = 20;
    m.unit = "ns/sample";
    m.note = "tare + mapping + one-cycle means at 1.4 Hz; baseline copies the last cycle into a matrix each sample";
    return {m};
}

}  // namespace finlab::bench
