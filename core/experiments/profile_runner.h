#pragma once
// Runs where the command changes with time: the paper's modulated sweeps (PAPER-TARGETS items
// 7 and 8) and step tests. Like the sweep runner it is a SampleConsumer: it commands the rig
// for the next sample from the profile at that sample's time, so it runs in virtual time on the
// simulator. The samples these runs write carry the cycle means' magnitude and angle.
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <vector>

#include "rig/acquisition.h"
#include "rig/rig_limits.h"
#include "signal/running_stats.h"

namespace finlab {

// magnitude_cycle_N = |(forward_cycle, lateral_cycle)|, angle_cycle_deg = atan2(lateral_cycle,
// forward_cycle): written after the standard sample columns.
QStringList forceVectorColumnNames();
std::vector<double> forceVectorColumns(const ProcessedSample& s);

struct ModulationProfile {
    enum class Kind { Amplitude, AmplitudeOffset };
    Kind kind = Kind::Amplitude;
    double f_hz = 1.4;
    double a_base_deg = 20.0;   // a = base + |swing * sin(2 pi a_mod t)|
    double a_swing_deg = 40.0;  // amplitude-offset: |(swing - |b|) sin(...)|, so a + |b| <= base + swing
    double a_mod_hz = 0.005;    // 0.005 (amplitude only), 0.004 (amplitude and offset)
    double b_amp_deg = 20.0;    // amplitude-offset: b = b_amp sin(2 pi b_mod t)
    double b_mod_hz = 0.002;
    double duration_s = 200.0;

    static ModulationProfile amplitude();        // PAPER-TARGETS item 7, one 200 s period pair
    static ModulationProfile amplitudeOffset();  // item 8, one 500 s offset period
    static bool parseKind(const QString& name, Kind* kind);
    TailWaveform at(double t_s) const;
    // Empty if every command of the profile is inside the limits, else the field at fault.
    QString check(const RigLimits& limits) const;
    QJsonObject toJson() const;
};

struct StepProfile {
    enum class Kind { Amplitude, Offset };
    Kind kind = Kind::Amplitude;
    double from = 0.0, to = 40.0;     // a (amplitude steps) or b (offset steps), deg
    TailWaveform operating_point{40.0, 0.0, 1.4};  // the other parameters
    double pre_s = 5.0, post_s = 10.0;
    int repeats = 1;                  // each: pre_s at `from`, then post_s at `to`

    static bool parseKind(const QString& name, Kind* kind);
    TailWaveform at(double t_s) const;
    double durationS() const { return repeats * (pre_s + post_s); }
    double stepTimeS(int repeat) const { return repeat * (pre_s + post_s) + pre_s; }
    QString check(const RigLimits& limits) const;
    QJsonObject toJson() const;
};

class ProfileRunner final : public SampleConsumer {
public:
    using Profile = std::function<TailWaveform(double t_s)>;
    ProfileRunner(Rig& rig, Profile profile, double duration_s);

    void consume(const ProcessedSample& s) override;
    void abort() { abort_requested_.store(true); }
    bool finished() const { return finished_; }
    bool aborted() const { return aborted_; }
    const QString& error() const { return error_; }
    double elapsedS() const { return elapsed_s_; }
    quint64 samples() const { return samples_; }

    // Drives the loop for the profile's duration (or until abort/*stop); centres the tail at the
    // end. False with *error on a device failure or a refused command.
    bool run(AcquisitionLoop& loop, QString* error, const std::atomic<bool>* stop = nullptr);

private:
    Rig& rig_;
    Profile profile_;
    double duration_s_;
    double dt_;
    bool started_ = false;
    double t0_ = 0.0;
    double elapsed_s_ = 0.0;
    quint64 samples_ = 0;
    TailWaveform commanded_;
    bool finished_ = false, aborted_ = false;
    std::atomic<bool> abort_requested_{false};
    QString error_;
};

// The settled levels around each step: means of the cycle-averaged magnitude and angle over
// the last `window_s` before the step and before the end of the repeat.
struct StepLevels {
    double magnitude_before_N = 0.0, magnitude_after_N = 0.0;
    double angle_before_deg = 0.0, angle_after_deg = 0.0;
};

class StepLevelMeter final : public SampleConsumer {
public:
    StepLevelMeter(StepProfile profile, double window_s = 2.0) : profile_(std::move(profile)), window_s_(window_s) {}
    void consume(const ProcessedSample& s) override;
    std::vector<StepLevels> levels() const;

private:
    StepProfile profile_;
    double window_s_;
    bool started_ = false;
    double t0_ = 0.0;
    std::vector<RunningStats> magnitude_, angle_;  // [2 * repeat + (0 before, 1 after)]
};

// How closely the cycle-averaged forward force follows a and the lateral force follows b over
// a modulated run (Pearson correlation over the samples with a whole cycle in the averager).
class FollowMeter final : public SampleConsumer {
public:
    void consume(const ProcessedSample& s) override;
    double forwardVsA() const;
    double lateralVsB() const;

private:
    struct Sums {
        double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        void add(double x, double y);
        double r() const;
    };
    Sums forward_a_, lateral_b_;
};

}  // namespace finlab
