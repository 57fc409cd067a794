#pragma once
// From a sensor wrench to the tail's forward and lateral force.
//
// The tail pushes on the end of a bar hanging below the sensor (bar along -z of the sensor
// frame). A forward force F along +x at r = (0, 0, -L) gives My = -L F; a lateral force along +y
// gives Mx = +L F. The paper divides the torque by the bar length because the FT300's force
// channels are too coarse below 1 N; the force channels stay available as an option.
#include <QString>

#include "rig/sample.h"
#include "signal/running_stats.h"

namespace finlab {

struct ForceMapping {
    enum class Source { Torque, Force };
    Source source = Source::Torque;
    double bar_length_m = 0.15;

    // Inline: they run for every sample of the 100 Hz stream, in the pipeline's hot path.
    double forward(const Wrench& tared) const { return source == Source::Torque ? -tared[My] / bar_length_m : tared[Fx]; }
    double lateral(const Wrench& tared) const { return source == Source::Torque ? tared[Mx] / bar_length_m : tared[Fy]; }
    static QString sourceName(Source s);
    static bool parseSource(const QString& name, Source* out);
};

// Host-side zero: the FT300 has no tare command.
struct TareOffsets {
    Wrench offset{};
    bool valid = false;
    Wrench apply(const Wrench& w) const
    {
        Wrench out = w;
        if (valid)
            for (int i = 0; i < 6; ++i)
                out[i] -= offset[i];
        return out;
    }
};

// Averages wrenches taken with the tail still, channel by channel.
class TareEstimator {
public:
    void add(const Wrench& w);
    std::size_t count() const { return stats_[0].count(); }
    TareOffsets result() const;

private:
    RunningStats stats_[6];
};

}  // namespace finlab
