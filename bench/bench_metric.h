#pragma once
// One benchmark figure: our value against a baseline measured in the same run, the ratio that
// the target applies to, and whether the ratio must be at least or at most the target.
#include <QString>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

namespace finlab::bench {

struct Metric {
    QString name;
    double value = 0.0;
    double baseline = 0.0;
    double ratio = 0.0;
    double target = 0.0;
    bool at_least = true;  // ratio >= target (else ratio <= target)
    QString unit;          // of value and baseline
    QString note;
    bool met() const { return at_least ? ratio >= target : ratio <= target; }
};

struct BenchOptions {
    bool quick = false;  // one short iteration: for the smoke test, not for figures
};

using Clock = std::chrono::steady_clock;

// Seconds the calling thread spent on a core running f (CLOCK_THREAD_CPUTIME_ID), not wall time:
// the machines are shared, and under load a wall clock counts the time other processes held the
// core. The timed work all runs on the calling thread. Latencies (bench_control) stay wall time.
inline double threadSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

inline double secondsOf(const std::function<void()>& f)
{
    const double t0 = threadSeconds();
    f();
    return threadSeconds() - t0;
}

// Runs a and b alternately `rounds` times and returns the median time of each: the machine is
// shared and noisy, so each pair sees the same conditions.
inline std::pair<double, double> medianPair(const std::function<void()>& a, const std::function<void()>& b, int rounds)
{
    std::vector<double> ta, tb;
    for (int i = 0; i < rounds; ++i) {
        ta.push_back(secondsOf(a));
        tb.push_back(secondsOf(b));
    }
    std::sort(ta.begin(), ta.end());
    std::sort(tb.begin(), tb.end());
    return {ta[ta.size() / 2], tb[tb.size() / 2]};
}

// Keeps the optimiser from dropping a computation whose result is otherwise unused.
inline void keep(double v)
{
    static volatile double sink;
    sink = v;
    (void)sink;
}

std::vector<Metric> pipelineMetrics(const BenchOptions& o);
std::vector<Metric> streamMetrics(const BenchOptions& o);
std::vector<Metric> simulatorMetrics(const BenchOptions& o);
std::vector<Metric> plotMetrics(const BenchOptions& o);
std::vector<Metric> experimentMetrics(const BenchOptions& o);
std::vector<Metric> controlMetrics(const BenchOptions& o);

}  // namespace finlab::bench
