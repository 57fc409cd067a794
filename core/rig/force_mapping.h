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

    // Torque over bar length, as a product with the reciprocal: AcquisitionPipeline folds the
    // mapping into one multiplier per channel (no division per sample) and must agree with these
    // to the last bit.
    double forward(const Wrench& tared) const { return tared[forwardChannel()] * forwardScale(); }
    double lateral(const Wrench& tared) const { return tared[lateralChannel()] * lateralScale(); }
    WrenchChannel forwardChannel() const { return source == Source::Torque ? My : Fx; }
    WrenchChannel lateralChannel() const { return source == Source::Torque ? Mx : Fy; }
    double forwardScale() const { return source == Source::Torque ? -(1.0 / bar_length_m) : 1.0; }
    double lateralScale() const { return source == Source::Torque ? 1.0 / bar_length_m : 1.0; }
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
