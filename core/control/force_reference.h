#pragma once
// Force references for tracking, written as `kind:key=value,…`:
//   step:to=N[,from=N][,at=S]            from (default 0) until at (default 1 s), then to
//   half-sine:min=N,max=N,period=S       r = min + (max - min) |sin(π t / period)|: one positive
//                                        hump per period, as in the paper's figures
//   ramp:from=N,to=N,duration=S[,at=S]   from, then a straight line over duration from at
//                                        (default 0), then held at to
//   csv:FILE                             columns t_s, reference_N, linear in between, held
//                                        before the first and after the last row
// Time t is in seconds from the start of tracking.
#include <QString>
#include <vector>

namespace finlab {

class ForceReference {
public:
    enum class Kind { Step, HalfSine, Ramp, Profile };

    // False with *error naming the field (or the CSV file and line).
    static bool parse(const QString& spec, ForceReference* out, QString* error);

    double at(double t_s) const;
    // Smallest and largest value over [0, duration].
    double minOver(double duration_s) const;
    double maxOver(double duration_s) const;
    // The time after which "after the first cycle" metrics count: one period of a half-sine,
    // the step or ramp start, the profile's first row.
    double firstCycleEnd() const;
    Kind kind() const { return kind_; }
    const QString& spec() const { return spec_; }

private:
    Kind kind_ = Kind::Step;
    QString spec_;
    double p0_ = 0.0, p1_ = 0.0, p2_ = 0.0, p3_ = 0.0;  // from/min, to/max, at/period, duration
    std::vector<double> t_, r_;                        // profile
};

}  // namespace finlab
