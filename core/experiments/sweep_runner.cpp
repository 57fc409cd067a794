#include "experiments/sweep_runner.h"

#include <cmath>
#include <numbers>

namespace finlab {

namespace {
// Sample phases of two runs agree to ~1e-9 cycles; decisions use a wider margin so that both
// runs take the same ones.
constexpr double kPhaseEps = 1e-6;
// Offset of the trim's rounding: an irrational-looking value keeps the rounding away from the
// half-integers that grid frequencies at 100 Hz produce (1.6 Hz: 62.5 samples per cycle).
constexpr double kTrimRounding = 0.3183;
}  // namespace

SweepRunner::SweepRunner(Rig& rig, SweepPlan plan, const TestDesign& design, std::vector<TestResult> done)
    : rig_(rig), plan_(std::move(plan)), design_(design), results_(std::move(done)),
      dt_(1.0 / rig.sampleRateHz())
{
}

bool SweepRunner::finished() const
{
    const State s = state_.load();
    return s == State::Finished || s == State::Aborted || s == State::Failed;
}

double SweepRunner::estimatedTimeLeftS() const { return finlab::estimatedTimeLeftS(plan_, design_.outlook(results_)); }

SweepProgress SweepRunner::progress() const
{
    SweepProgress p;
    p.completed = results_.size();
    const DesignOutlook o = design_.outlook(results_);
    p.planned = results_.size() + o.known.size() + o.unknown_upper;
    for (const TestResult& r : results_)
        p.elapsed_s += r.duration_s;
    p.remaining_s = finlab::estimatedTimeLeftS(plan_, o);
    if (!results_.empty())
        p.last = results_.back();
    return p;
}

void SweepRunner::fail(const QString& why)
{
    error_ = why;
    rig_.centre();
    has_active_ = false;
    state_.store(State::Failed);
}

void SweepRunner::interrupt()
{
    if (finished())
        return;
    rig_.centre();
    has_active_ = false;
    warm_ups_left_ = 0;
    state_.store(State::Paused);  // the next sample restarts, as after resume()
    ++interruptions_;
}

bool SweepRunner::command(const TailWaveform& w, quint64 index, bool warm_up, double t_begin)
{
    rig_.beginTest(index);
    QString why;
    if (!rig_.setWaveform(w, &why)) {
        fail(QStringLiteral("test %1: %2").arg(index).arg(why));
        return false;
    }
    active_ = Active{};
    active_.w = w;
    active_.index = index;
    active_.warm_up = warm_up;
    active_.t_begin = t_begin;
    active_.settle_cycles = plan_.settlingCyclesAt(w.f_hz);
    has_active_ = true;
    state_.store(warm_up ? State::WarmUp : State::Testing);
    return true;
}

void SweepRunner::startNext(bool warm_up, double t_begin)
{
    const std::optional<TailWaveform> next = design_.next(results_);
    if (warm_up && next && !results_.empty())
        warm_ups_left_ = std::min<std::size_t>(kWarmUpTests, results_.size());
    if (warm_ups_left_ > 0 && next) {
        // Replay the last completed tests, oldest first, so the tank's slow lags carry the same
        // history into the next test as in an uninterrupted run.
        const TestResult& replay = results_[results_.size() - warm_ups_left_--];
        command(replay.waveform, replay.index, true, t_begin);
        return;
    }
    warm_ups_left_ = 0;
    if (!next) {
        rig_.centre();
        has_active_ = false;
        state_.store(State::Finished);
        return;
    }
    command(*next, results_.size(), false, t_begin);
}

void SweepRunner::consume(const ProcessedSample& s)
{
    if (finished())
        return;
    SampleRole role;
    handle(s, &role);
    if (callbacks_.sample)
        callbacks_.sample(s, role);
}

void SweepRunner::handle(const ProcessedSample& s, SampleRole* role)
{
    if (abort_requested_.load()) {
        rig_.centre();
        has_active_ = false;
        state_.store(State::Aborted);
        return;
    }
    if (pause_requested_.load()) {
        if (state_.load() != State::Paused) {
            rig_.centre();
            has_active_ = false;
            state_.store(State::Paused);
        }
        return;
    }
    if (state_.load() == State::Starting || state_.load() == State::Paused) {
        startNext(!results_.empty(), s.raw.t_s);
        return;
    }
    if (!has_active_)
        return;

    Active& t = active_;
    const double phase = s.raw.phase_cycles;
    if (!t.warm_up)
        role->test = static_cast<qint64>(t.index);
    if (t.trimming) {
        if (s.raw.waveform == t.trim && phase + t.trim.f_hz * dt_ >= t.trim_target - kPhaseEps)
            startNext(false, s.raw.t_s);
        return;
    }
    if (!t.started) {
        if (!(s.raw.waveform == t.w))
            return;  // the command has not reached the rig yet
        t.started = true;
        t.p0 = phase;
    }
    const double rel = phase - t.p0;
    if (rel >= t.settle_cycles + plan_.cycles_per_test - kPhaseEps) {
        endMeasurement(s);
        return;
    }
    if (rel >= t.settle_cycles - kPhaseEps) {
        t.forward.add(s.forward_N);
        t.lateral.add(s.lateral_N);
        role->measured = !t.warm_up;
    }
}

void SweepRunner::endMeasurement(const ProcessedSample& s)
{
    Active& t = active_;
    if (!t.warm_up) {
        TestResult r;
        r.index = t.index;
        r.waveform = t.w;
        r.forward_N = t.forward.mean();
        r.lateral_N = t.lateral.mean();
        r.forward_sd_N = t.forward.sd();
        r.lateral_sd_N = t.lateral.sd();
        r.magnitude_N = std::hypot(r.forward_N, r.lateral_N);
        r.angle_deg = std::atan2(r.lateral_N, r.forward_N) * 180.0 / std::numbers::pi;
        r.cycles = plan_.cycles_per_test;
        r.samples = t.forward.count();
        r.duration_s = s.raw.t_s - t.t_begin;
        results_.push_back(r);
        QString why;
        if (callbacks_.test_completed && !callbacks_.test_completed(r, &why)) {
            fail(why);
            return;
        }
        if (callbacks_.progress)
            callbacks_.progress(progress());
    }
    // End on a whole cycle: the next sample's phase, rounded up to the next integer, reached in
    // N samples at f' <= f.
    const double next_phase = s.raw.phase_cycles + t.w.f_hz * dt_;
    const double target = std::ceil(next_phase - kPhaseEps);
    const double gap = target - next_phase;
    if (gap < kPhaseEps || (!t.warm_up && !design_.next(results_))) {
        startNext(false, s.raw.t_s);
        return;
    }
    const double n = std::floor(gap / (t.w.f_hz * dt_) + kTrimRounding) + 1.0;
    t.trim = {t.w.a_deg, t.w.b_deg, gap / (n * dt_)};
    t.trim_target = target;
    t.trimming = true;
    QString why;
    if (!rig_.setWaveform(t.trim, &why))
        fail(QStringLiteral("test %1: ending the last cycle: %2").arg(t.index).arg(why));
}

bool SweepRunner::run(AcquisitionLoop& loop, QString* error, const std::atomic<bool>* stop)
{
    loop.addConsumer(this);
    OutageHandling outage;
    outage.patience_reads = outage_patience_reads_;
    outage.lost = [this](const QString&) { interrupt(); };
    outage.stop = stop;  // an abort while the device is out ends the wait
    loop.setOutageHandling(outage);
    const bool ok = loop.runUntil(
        [&](const ProcessedSample&) {
            if (stop && stop->load())
                abort();
            return finished();
        },
        error);
    loop.removeConsumer(this);
    loop.setOutageHandling({});
    rig_.centre();
    if (!ok && stop && stop->load() && state_.load() == State::Paused && isRecoverableOutage(rig_.health())) {
        // Stopped while an outage was waited out: an abort, like one between two samples.
        has_active_ = false;
        state_.store(State::Aborted);
        return true;
    }
    if (!ok) {
        has_active_ = false;
        state_.store(State::Failed);
        error_ = *error;
        return false;
    }
    if (state_.load() == State::Failed) {
        *error = error_;
        return false;
    }
    return true;
}

}  // namespace finlab
