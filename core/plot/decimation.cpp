#include "plot/decimation.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

QList<QList<QPointF>> decimateInRuns(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                     std::size_t last, double x0, double x1, int columns, double gap,
                                     const MinMaxPyramid* y_extremes)
{
    QList<QList<QPointF>> runs;
    last = std::min({last, x.size(), y.size()});
    if (first >= last)
        return runs;
    // Row `i` is the first kept one of a pixel column (or any kept row when not decimated): the
    // previous kept row is its neighbour among the non-NaN rows, so their x step is the data's.
    double previous_x = std::numeric_limits<double>::quiet_NaN();
    columns = std::max(columns, 1);
    const bool all_rows = last - first <= 4 * static_cast<std::size_t>(columns) || !(x1 > x0);
    auto runFor = [&](std::size_t i) -> QList<QPointF>& {
        if (runs.isEmpty() || x[i] - previous_x > gap) {
            runs.append(QList<QPointF>());
            if (runs.size() == 1)  // usually the only one
                runs.back().reserve(all_rows ? static_cast<qsizetype>(last - first) : 4 * columns + 4);
        }
        return runs.back();
    };
    if (all_rows) {
        for (std::size_t i = first; i < last; ++i)
            if (!std::isnan(y[i])) {
                runFor(i).append(QPointF(x[i], y[i]));
                previous_x = x[i];
            }
        return runs;
    }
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
                    appendPicks(x, y, i_first, e.i_min, e.i_max, i_last, runFor(i_first));
                    previous_x = x[i_last];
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
        appendPicks(x, y, i_first, i_min, i_max, i_last, runFor(i_first));
        previous_x = x[i_last];
    }
    return runs;
}

QList<QPointF> decimatePerColumn(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                 std::size_t last, double x0, double x1, int columns, const MinMaxPyramid* y_extremes)
{
    QList<QList<QPointF>> runs =
        decimateInRuns(x, y, first, last, x0, x1, columns, std::numeric_limits<double>::infinity(), y_extremes);
    return runs.isEmpty() ? QList<QPointF>() : std::move(runs.front());
}

}  // namespace finlab
