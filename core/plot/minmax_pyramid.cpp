#include "plot/minmax_pyramid.h"

#include <algorithm>
#include <cmath>

namespace finlab {

namespace {

// The earlier index wins a tie, so pieces may be merged in any order and the result is still the
// first row holding the extreme, as a left-to-right scan finds it.
std::size_t lower(const std::vector<double>& y, std::size_t a, std::size_t b)
{
    if (a == MinMaxPyramid::npos) return b;
    if (b == MinMaxPyramid::npos) return a;
    return y[b] < y[a] || (y[b] == y[a] && b < a) ? b : a;
}

std::size_t higher(const std::vector<double>& y, std::size_t a, std::size_t b)
{
    if (a == MinMaxPyramid::npos) return b;
    if (b == MinMaxPyramid::npos) return a;
    return y[b] > y[a] || (y[b] == y[a] && b < a) ? b : a;
}

void scan(const std::vector<double>& y, std::size_t first, std::size_t last, MinMaxPyramid::Extremes& e)
{
    for (std::size_t i = first; i < last; ++i) {
        if (std::isnan(y[i]))
            continue;
        e.i_min = lower(y, e.i_min, i);
        e.i_max = higher(y, e.i_max, i);
    }
}

}  // namespace

void MinMaxPyramid::update(const std::vector<double>& y)
{
    if (levels_.empty())
        levels_.emplace_back();
    const auto widen = [](std::size_t i) { return i == kNone ? npos : std::size_t(i); };
    const auto narrow = [](std::size_t i) { return i == npos ? kNone : static_cast<std::uint32_t>(i); };
    while ((levels_[0].size() + 1) * kBlock <= y.size()) {
        Extremes e;
        const std::size_t first = levels_[0].size() * kBlock;
        scan(y, first, first + kBlock, e);
        levels_[0].push_back({narrow(e.i_min), narrow(e.i_max)});
        // Every completed pair below completes one entry of the level above.
        for (std::size_t k = 0; levels_[k].size() % 2 == 0; ++k) {
            if (k + 1 == levels_.size())
                levels_.emplace_back();
            const Entry& a = levels_[k][levels_[k].size() - 2];
            const Entry& b = levels_[k].back();
            const Entry up{narrow(lower(y, widen(a.i_min), widen(b.i_min))), narrow(higher(y, widen(a.i_max), widen(b.i_max)))};
            levels_[k + 1].push_back(up);
        }
    }
}

MinMaxPyramid::Extremes MinMaxPyramid::extremes(const std::vector<double>& y, std::size_t first, std::size_t last) const
{
    Extremes e;
    last = std::min(last, y.size());
    if (first >= last)
        return e;
    // Whole indexed blocks [lo, hi); the rows outside them are scanned.
    std::size_t lo = (first + kBlock - 1) / kBlock;
    std::size_t hi = std::min(last / kBlock, levels_.empty() ? 0 : levels_[0].size());
    if (lo >= hi) {
        scan(y, first, last, e);
        return e;
    }
    scan(y, first, lo * kBlock, e);
    scan(y, hi * kBlock, last, e);
    const auto take = [&](const Entry& entry) {
        if (entry.i_min != kNone) e.i_min = lower(y, e.i_min, entry.i_min);
        if (entry.i_max != kNone) e.i_max = higher(y, e.i_max, entry.i_max);
    };
    // Climb: an odd block at either end is taken on its own, the even-aligned rest is covered by
    // half as many blocks one level up.
    for (std::size_t k = 0; lo < hi; ++k, lo /= 2, hi /= 2) {
        if (lo & 1) take(levels_[k][lo++]);
        if (hi & 1) take(levels_[k][--hi]);
    }
    return e;
}

}  // namespace finlab
