#pragma once
// What a sweep is asked to do: the ranges and steps of a, b and f, how long each test flaps, the
// rig's limits and the order of the tests. A value type, loaded from and saved to JSON; the
// built-in presets `paper` and `adaptive` are JSON files embedded in the library.
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "rig/rig_limits.h"
#include "signal/waveform.h"

namespace finlab {

struct ParameterRange {
    double from = 0.0;
    double to = 0.0;
    double step = 1.0;

    // from, from + step, ... up to `to` (inclusive), rounded to 1e-9 so that 3 * 0.2 is 0.6.
    std::vector<double> values() const;
};

struct AdaptiveSettings {
    double coarse_f_step_hz = 0.4;      // spacing of the first frequency scan
    double refine_half_width_hz = 0.4;  // the amplitude sweep covers best coarse f +- this
};

struct SweepPlan {
    enum class Strategy { Grid, Adaptive };
    enum class Ordering { Serpentine, Raster };

    QString name = "custom";
    QString description;
    Strategy strategy = Strategy::Grid;
    ParameterRange a{5.0, 60.0, 5.0};
    ParameterRange b{-20.0, 20.0, 5.0};
    ParameterRange f{0.2, 20.0, 0.2};
    int cycles_per_test = 5;
    int settling_cycles = 2;
    // At least this long before measuring, whatever f: the forces reach the sensor through a lag
    // of some 0.2 s plus a time constant, so two cycles at a high frequency would be too short.
    double min_settling_s = 1.0;
    Ordering ordering = Ordering::Serpentine;
    RigLimits limits;
    AdaptiveSettings adaptive;

    // Every allowed grid point, in the plan's order. Serpentine: b outermost, a and f reversing
    // direction at each turn, so that consecutive tests differ by one step of one parameter.
    std::vector<TailWaveform> gridPoints() const;

    // Whole cycles of settling at frequency f (settling_cycles, or more to cover min_settling_s).
    int settlingCyclesAt(double f_hz) const;
    // Tank time one test takes: settling, measuring, and on average half a cycle to end the
    // test on a whole cycle.
    double testDurationS(const TailWaveform& w) const;

    QJsonObject toJson() const;
    // Strict: unknown keys, wrong types, empty ranges and ranges outside `limits` (the rig's
    // limits, or the plan's own stricter ones) are refused with a message naming the field.
    static bool fromJson(const QJsonObject& json, const RigLimits& rig_limits, SweepPlan* plan, QString* error);
    static bool load(const QString& path, const RigLimits& rig_limits, SweepPlan* plan, QString* error);
    bool save(const QString& path, QString* error) const;

    // The built-in plans, checked against the given rig limits.
    static QStringList presetNames();
    static bool preset(const QString& name, const RigLimits& rig_limits, SweepPlan* plan, QString* error);
};

QString strategyName(SweepPlan::Strategy s);

}  // namespace finlab
