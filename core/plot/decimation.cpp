#include "plot/decimation.h"

#include <algorithm>
#include <cmath>

namespace finlab {

namespace {

// Below this many rows a pixel column is cheaper to scan than to look up.
constexpr std::size_t kLookupRows = 2 * MinMaxPyramid::kBlock;

void appendPicks(const std::vector<double>& x, const std::vector<double>& y, std::size_t i_first, std::size_t i_min,
                 std::size_t i_max, std::size_t i_last, QList<QPointF>& out)
{
    const std::size_t picks[4] = {i_first, std::min(i_min, i_max), std::max(i_min, i_max), i_last};
    std::size_t previous = MinMaxPyramid::npos;
    for (std::size_t p : picks)
        if (p != previous) {
            out.append(QPointF(x[p], y[p]));
            previous = p;
        }
}

}  // namespace

QList<QPointF> decimatePerColumn(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                 std::size_t last, double x0, double x1, int columns, const MinMaxPyramid* y_extremes)
{
    QList<QPointF> out;
    last = std::min({last, x.size(), y.size()});
    if (first >= last)
        return out;
    columns = std::max(columns, 1);
    if (last - first <= 4 * static_cast<std::size_t>(columns) || !(x1 > x0)) {
        out.reserve(static_cast<qsizetype>(last - first));
        for (std::size_t i = first; i < last; ++i)
            if (!std::isnan(y[i]))
                out.append(QPointF(x[i], y[i]));
        return out;
    }
    out.reserve(4 * columns + 4);
    const double column_width = (x1 - x0) / columns;
    std::size_t i = first;
    while (i < last) {
        // The right edge of the column x[i] falls in; comparing against it avoids a floor() per row.
        if (std::isnan(x[i])) {
            ++i;
            continue;
        }
        const double col = std::floor((x[i] - x0) / column_width);
        double edge = x0 + (col + 1.0) * column_width;
        // When x[i] sits on a column edge, rounding can put the edge at or below it: move on a
        // column, or the loop below would never advance.
        while (!(x[i] < edge) && std::isfinite(x[i]))
            edge += column_width;
        if (y_extremes) {
            // Rows of this column: up to the first x at or past the edge (x is non-decreasing).
            const std::size_t end = static_cast<std::size_t>(
                std::lower_bound(x.begin() + static_cast<std::ptrdiff_t>(i), x.begin() + static_cast<std::ptrdiff_t>(last), edge) -
                x.begin());
            if (end - i >= kLookupRows) {
                const MinMaxPyramid::Extremes e = y_extremes->extremes(y, i, end);
                if (e.i_min != MinMaxPyramid::npos) {
                    std::size_t i_first = i, i_last = end - 1;
                    while (std::isnan(y[i_first])) ++i_first;  // stops at e.i_min at the latest
                    while (std::isnan(y[i_last])) --i_last;
                    appendPicks(x, y, i_first, e.i_min, e.i_max, i_last, out);
                }
                i = end;
                continue;
            }
        }
        std::size_t i_first = last, i_min = last, i_max = last, i_last = last;
        for (; i < last && x[i] < edge; ++i) {
            const double v = y[i];
            if (std::isnan(v))
                continue;
            if (i_first == last)
                i_first = i_min = i_max = i;
            else if (v < y[i_min])
                i_min = i;
            else if (v > y[i_max])
                i_max = i;
            i_last = i;
        }
        if (i_first == last)
            continue;
        appendPicks(x, y, i_first, i_min, i_max, i_last, out);
    }
    return out;
}

}  // namespace finlab
