#pragma once
// What a sweep measured, test by test, and what it concludes: the best regime, the share of
// regimes that push backwards, and the controllable subspace.
#include <QJsonObject>
#include <QStringList>
#include <optional>
#include <vector>

#include "signal/waveform.h"

namespace finlab {

struct TestResult {
    quint64 index = 0;        // position in the session, from 0
    TailWaveform waveform;
    double forward_N = 0.0;   // means over the measured whole cycles
    double lateral_N = 0.0;
    double forward_sd_N = 0.0;  // standard deviations of the samples in those cycles
    double lateral_sd_N = 0.0;
    double magnitude_N = 0.0;   // |(forward, lateral)| of the means
    double angle_deg = 0.0;     // atan2(lateral, forward) of the means
    int cycles = 0;
    quint64 samples = 0;
    double duration_s = 0.0;    // tank time of the test: transition, settling, measuring

    QJsonObject toJson() const;
    static bool fromJson(const QJsonObject& o, TestResult* r);
};

// results.csv columns, in this order.
QStringList resultCsvColumns();
std::vector<double> resultCsvRow(const TestResult& r);

// Where the fin can be steered: at one frequency, the amplitudes over which (at b near 0) the
// forward force is positive, rises with a and stands clear of the onset (at least
// kOnsetShare of the top force), while the side force follows b.
struct ControllableRange {
    double f_hz = 0.0;
    double a_min_deg = 0.0;
    double a_max_deg = 0.0;
    double forward_at_max_N = 0.0;
    double slope_N_per_deg = 0.0;            // least-squares slope of forward over the range
    std::optional<bool> side_follows_b;      // unset when no offsets were tested in the range
    double side_correlation = 0.0;           // mean Pearson r of lateral vs b over the range's a
};

struct SweepSummary {
    std::size_t tests = 0;
    TestResult best;
    double negative_share = 0.0;
    std::optional<ControllableRange> controllable;  // the frequency with the largest force
    double band_f_min_hz = 0.0, band_f_max_hz = 0.0; // neighbouring frequencies that also qualify
    std::vector<ControllableRange> ranges;           // every qualifying frequency, ascending f
    double experiment_time_s = 0.0;

    QJsonObject toJson() const;
};

inline constexpr double kOnsetShare = 0.15;
inline constexpr double kSideCorrelationMin = 0.9;

SweepSummary analyseSweep(const std::vector<TestResult>& results);
// The qualifying range at one frequency, if any (used by the adaptive design mid-sweep too).
std::optional<ControllableRange> controllableAt(const std::vector<TestResult>& results, double f_hz);

}  // namespace finlab
