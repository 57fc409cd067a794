#include "rig/wrench_encoding.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace finlab {

RawWrench encodeWrench(const Wrench& w)
{
    RawWrench raw{};
    for (int i = 0; i < 6; ++i) {
        const double counts = std::round(w[i] * channelScale(i));
        const double lo = std::numeric_limits<std::int16_t>::min();
        const double hi = std::numeric_limits<std::int16_t>::max();
        raw[i] = static_cast<std::int16_t>(std::clamp(std::isfinite(counts) ? counts : 0.0, lo, hi));
    }
    return raw;
}

Wrench decodeWrench(const RawWrench& raw)
{
    Wrench w{};
    for (int i = 0; i < 6; ++i)
        w[i] = raw[i] / channelScale(i);
    return w;
}

}  // namespace finlab
