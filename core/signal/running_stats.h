#pragma once
// Welford's running mean and variance: numerically stable where E[x^2] - mean^2 is not.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace finlab {

class RunningStats {
public:
    void add(double x)
    {
        ++n_;
        const double delta = x - mean_;
        mean_ += delta / static_cast<double>(n_);
        m2_ += delta * (x - mean_);
        min_ = std::min(min_, x);
        max_ = std::max(max_, x);
    }
    void clear() { *this = RunningStats{}; }

    std::size_t count() const { return n_; }
    double mean() const { return n_ ? mean_ : std::numeric_limits<double>::quiet_NaN(); }
    // Sample standard deviation (n - 1).
    double sd() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : 0.0; }
    double min() const { return n_ ? min_ : std::numeric_limits<double>::quiet_NaN(); }
    double max() const { return n_ ? max_ : std::numeric_limits<double>::quiet_NaN(); }

private:
    std::size_t n_ = 0;
    double mean_ = 0.0;
    double m2_ = 0.0;
    double min_ = std::numeric_limits<double>::infinity();
    double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace finlab
