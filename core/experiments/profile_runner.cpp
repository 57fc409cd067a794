#include "experiments/profile_runner.h"

#include <cmath>
#include <numbers>

#include "io/csv_writer.h"

namespace finlab {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

QStringList forceVectorColumnNames() { return {"magnitude_cycle_N", "angle_cycle_deg"}; }

std::vector<double> forceVectorColumns(const ProcessedSample& s)
{
    if (std::isnan(s.forward_cycle_N) || std::isnan(s.lateral_cycle_N))
        return {NAN, NAN};
    return {std::hypot(s.forward_cycle_N, s.lateral_cycle_N),
            std::atan2(s.lateral_cycle_N, s.forward_cycle_N) * 180.0 / std::numbers::pi};
}

ModulationProfile ModulationProfile::amplitude() { return {}; }

ModulationProfile ModulationProfile::amplitudeOffset()
{
    ModulationProfile p;
    p.kind = Kind::AmplitudeOffset;
    p.a_mod_hz = 0.004;
    p.duration_s = 500.0;
    return p;
}

bool ModulationProfile::parseKind(const QString& name, Kind* kind)
{
    if (name == "amplitude")
        *kind = Kind::Amplitude;
    else if (name == "amplitude-offset")
        *kind = Kind::AmplitudeOffset;
    else
        return false;
    return true;
}

TailWaveform ModulationProfile::at(double t) const
{
    if (kind == Kind::Amplitude)
        return {a_base_deg + std::abs(a_swing_deg * std::sin(kTwoPi * a_mod_hz * t)), 0.0, f_hz};
    const double b = b_amp_deg * std::sin(kTwoPi * b_mod_hz * t);
    return {a_base_deg + std::abs((a_swing_deg - std::abs(b)) * std::sin(kTwoPi * a_mod_hz * t)), b, f_hz};
}

QString ModulationProfile::check(const RigLimits& limits) const
{
    if (!(duration_s > 0.0))
        return QStringLiteral("--duration: must be greater than 0 s");
    if (a_base_deg < 0.0 || a_swing_deg < 0.0)
        return QStringLiteral("--a-base, --a-swing: must not be negative");
    if (a_mod_hz < 0.0 || b_mod_hz < 0.0)
        return QStringLiteral("--a-mod, --b-mod: must not be negative");
    if (kind == Kind::AmplitudeOffset && b_amp_deg > a_swing_deg)
        return QStringLiteral("--b-amp: %1 deg exceeds --a-swing %2 deg (a + |b| would not stay below base + swing)")
            .arg(b_amp_deg).arg(a_swing_deg);
    // The extremes: the largest stroke (at b = 0) and the largest offset with the smallest stroke.
    const QString top = limits.check({a_base_deg + a_swing_deg, 0.0, f_hz});
    if (!top.isEmpty())
        return "largest command: " + top;
    if (kind == Kind::AmplitudeOffset) {
        const QString side = limits.check({a_base_deg, b_amp_deg, f_hz});
        if (!side.isEmpty())
            return "largest offset: " + side;
    }
    return {};
}

QJsonObject ModulationProfile::toJson() const
{
    QJsonObject o{{"profile", kind == Kind::Amplitude ? "amplitude" : "amplitude-offset"},
                  {"f_Hz", f_hz}, {"a_base_deg", a_base_deg}, {"a_swing_deg", a_swing_deg},
                  {"a_mod_Hz", a_mod_hz}, {"duration_s", duration_s}};
    if (kind == Kind::AmplitudeOffset) {
        o["b_amp_deg"] = b_amp_deg;
        o["b_mod_Hz"] = b_mod_hz;
    }
    return o;
}

bool StepProfile::parseKind(const QString& name, Kind* kind)
{
    if (name == "amplitude")
        *kind = Kind::Amplitude;
    else if (name == "offset")
        *kind = Kind::Offset;
    else
        return false;
    return true;
}

TailWaveform StepProfile::at(double t) const
{
    const double period = pre_s + post_s;
    const double in_repeat = t - std::floor(t / period) * period;
    const double v = (t < durationS() && in_repeat >= pre_s) ? to : from;
    TailWaveform w = operating_point;
    (kind == Kind::Amplitude ? w.a_deg : w.b_deg) = v;
    return w;
}

QString StepProfile::check(const RigLimits& limits) const
{
    if (repeats < 1)
        return QStringLiteral("--repeats: must be at least 1");
    if (!(pre_s > 0.0) || !(post_s > 0.0))
        return QStringLiteral("--pre, --post: must be greater than 0 s");
    for (double v : {from, to}) {
        TailWaveform w = operating_point;
        (kind == Kind::Amplitude ? w.a_deg : w.b_deg) = v;
        const QString why = limits.check(w);
        if (!why.isEmpty())
            return QStringLiteral("%1: %2").arg(v == from ? "--from" : "--to", why);
    }
    return {};
}

QJsonObject StepProfile::toJson() const
{
    return {{"kind", kind == Kind::Amplitude ? "amplitude" : "offset"},
            {"from", from}, {"to", to},
            {"a_deg", operating_point.a_deg}, {"b_deg", operating_point.b_deg}, {"f_Hz", operating_point.f_hz},
            {"pre_s", pre_s}, {"post_s", post_s}, {"repeats", repeats}};
}

ProfileRunner::ProfileRunner(Rig& rig, Profile profile, double duration_s)
    : rig_(rig), profile_(std::move(profile)), duration_s_(duration_s), dt_(1.0 / rig.sampleRateHz())
{
}

void ProfileRunner::consume(const ProcessedSample& s)
{
    if (finished_)
        return;
    if (abort_requested_.load()) {
        rig_.centre();
        finished_ = aborted_ = true;
        return;
    }
    if (!started_) {
        started_ = true;
        t0_ = s.raw.t_s;
    }
    ++samples_;
    elapsed_s_ = s.raw.t_s - t0_;
    // This sample is the run's last when the next one would be at or past the duration.
    if (elapsed_s_ + dt_ >= duration_s_ - 1e-9) {
        rig_.centre();
        finished_ = true;
        return;
    }
    // A command takes effect at the next sample: give it the profile's value for that time.
    const TailWaveform w = profile_(elapsed_s_ + dt_);
    if (w == commanded_)
        return;
    QString why;
    if (!rig_.setWaveform(w, &why)) {
        error_ = QStringLiteral("t = %1 s: %2").arg(elapsed_s_ + dt_).arg(why);
        rig_.centre();
        finished_ = true;
        return;
    }
    commanded_ = w;
}

bool ProfileRunner::run(AcquisitionLoop& loop, QString* error, const std::atomic<bool>* stop)
{
    // The first sample of the run already carries the profile's start.
    commanded_ = profile_(0.0);
    if (!rig_.setWaveform(commanded_, error)) {
        *error = QStringLiteral("t = 0 s: %1").arg(*error);
        rig_.centre();
        return false;
    }
    loop.addConsumer(this);
    const bool ok = loop.runUntil(
        [&](const ProcessedSample&) {
            if (stop && stop->load())
                abort();
            return finished_;
        },
        error);
    loop.removeConsumer(this);
    rig_.centre();
    if (!ok)
        return false;
    if (!error_.isEmpty()) {
        *error = error_;
        return false;
    }
    return true;
}

void StepLevelMeter::consume(const ProcessedSample& s)
{
    if (!started_) {
        started_ = true;
        t0_ = s.raw.t_s;
        magnitude_.assign(2 * static_cast<std::size_t>(profile_.repeats), {});
        angle_.assign(magnitude_.size(), {});
    }
    const std::vector<double> v = forceVectorColumns(s);
    if (std::isnan(v[0]))
        return;
    // As the samples CSV holds times (toMicro): a sample that falls on a window's edge then lands
    // on the same side whether the levels are taken live or from the file.
    const double t = toMicro(s.raw.t_s - t0_);
    for (int k = 0; k < profile_.repeats; ++k) {
        const double step = profile_.stepTimeS(k);
        const double end = step + profile_.post_s;
        const int slot = t < step && t >= step - window_s_ ? 0 : (t < end && t >= end - window_s_ ? 1 : -1);
        if (slot < 0)
            continue;
        magnitude_[2 * k + slot].add(v[0]);
        angle_[2 * k + slot].add(v[1]);
    }
}

std::vector<StepLevels> StepLevelMeter::levels() const
{
    std::vector<StepLevels> out;
    for (std::size_t k = 0; k + 1 < magnitude_.size(); k += 2)
        out.push_back({magnitude_[k].mean(), magnitude_[k + 1].mean(), angle_[k].mean(), angle_[k + 1].mean()});
    return out;
}

void FollowMeter::Sums::add(double x, double y)
{
    n += 1; sx += x; sy += y; sxx += x * x; syy += y * y; sxy += x * y;
}

double FollowMeter::Sums::r() const
{
    // Plain sums are enough here: a and b are O(10) and the forces O(1), over at most a few
    // hundred thousand samples.
    const double cxy = sxy - sx * sy / n, cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n;
    return n > 2 && cxx > 0 && cyy > 0 ? cxy / std::sqrt(cxx * cyy) : NAN;
}

void FollowMeter::consume(const ProcessedSample& s)
{
    if (std::isnan(s.forward_cycle_N))
        return;
    forward_a_.add(s.raw.waveform.a_deg, s.forward_cycle_N);
    lateral_b_.add(s.raw.waveform.b_deg, s.lateral_cycle_N);
}

double FollowMeter::forwardVsA() const { return forward_a_.r(); }
double FollowMeter::lateralVsB() const { return lateral_b_.r(); }

}  // namespace finlab
