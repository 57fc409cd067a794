#include "identification/static_inverse.h"

#include <algorithm>
#include <cmath>

namespace finlab {

StaticModelInverse::StaticModelInverse(StaticModel model, RigLimits limits, bool stay_in_fitted_range)
    : model_(std::move(model)), limits_(limits), stay_in_fitted_range_(stay_in_fitted_range)
{
}

bool StaticModelInverse::allowedAmplitudes(double b_deg, double f_hz, double* a_lo, double* a_hi, QString* error) const
{
    // Probe the limits with a zero amplitude: that checks b and f on their own.
    QString why = limits_.check({0.0, b_deg, f_hz});
    if (why.isEmpty() && !(f_hz > 0.0))
        why = QStringLiteral("f = %1 Hz must be greater than 0").arg(f_hz);
    if (!why.isEmpty()) {
        *error = why;
        return false;
    }
    double lo = 0.0, hi = limits_.maxAmplitude(b_deg, f_hz);
    if (stay_in_fitted_range_ && model_.a_max > model_.a_min) {
        lo = std::max(lo, model_.a_min);
        hi = std::min(hi, model_.a_max);
    }
    if (!(hi >= lo)) {
        *error = QStringLiteral("at b = %1 deg, f = %2 Hz the rig allows a up to %3 deg, below the fitted range %4..%5 deg")
                     .arg(b_deg).arg(f_hz).arg(limits_.maxAmplitude(b_deg, f_hz)).arg(model_.a_min).arg(model_.a_max);
        return false;
    }
    *a_lo = lo;
    *a_hi = hi;
    return true;
}

bool StaticModelInverse::amplitudeFor(double force, double b_deg, double f_hz, FeedforwardCommand* out,
                                      QString* error) const
{
    double lo = 0, hi = 0;
    if (!allowedAmplitudes(b_deg, f_hz, &lo, &hi, error))
        return false;
    auto g = [&](double a) { return model_.steadyState(a, b_deg) - force; };
    // A polynomial basket may turn over: scan for the first sign change, then bisect it. Bisection
    // to the last bit is cheaper to trust than a hand-rolled Brent for a one-off command.
    const int scan = 512;
    double a0 = lo, g0 = g(lo);
    double fmin = g0, fmax = g0;
    for (int i = 1; i <= scan; ++i) {
        const double a1 = lo + (hi - lo) * i / scan;
        const double g1 = g(a1);
        fmin = std::min(fmin, g1);
        fmax = std::max(fmax, g1);
        if (g0 == 0.0) {
            *out = {a0, force};
            return true;
        }
        if ((g0 < 0) != (g1 < 0) || g1 == 0.0) {
            double l = a0, h = a1, gl = g0;
            for (int k = 0; k < 200 && h - l > 1e-12 * std::max(1.0, h); ++k) {
                const double mid = 0.5 * (l + h);
                const double gm = g(mid);
                if ((gm < 0) == (gl < 0)) {
                    l = mid;
                    gl = gm;
                } else {
                    h = mid;
                }
            }
            const double a = 0.5 * (l + h);
            *out = {a, model_.steadyState(a, b_deg)};
            return true;
        }
        a0 = a1;
        g0 = g1;
    }
    *error = QStringLiteral("a %1 of %2 is out of reach at b = %3 deg, f = %4 Hz: the model gives %5 .. %6 "
                            "for a in %7 .. %8 deg (rig limits%9)")
                 .arg(model_.target.isEmpty() ? QStringLiteral("force") : model_.target)
                 .arg(force).arg(b_deg).arg(f_hz).arg(fmin + force).arg(fmax + force).arg(lo).arg(hi)
                 .arg(stay_in_fitted_range_ ? QStringLiteral(" and the fitted range") : QString());
    return false;
}

}  // namespace finlab
