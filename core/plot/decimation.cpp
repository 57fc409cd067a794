#include "plot/decimation.h"

#include <algorithm>
#include <cmath>

namespace finlab {

QList<QPointF> decimatePerColumn(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                 std::size_t last, double x0, double x1, int columns)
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
    const double per_column = columns / (x1 - x0);
    std::size_t i = first;
    while (i < last) {
        const long col = static_cast<long>(std::floor((x[i] - x0) * per_column));
        std::size_t i_first = last, i_min = last, i_max = last, i_last = last;
        for (; i < last && static_cast<long>(std::floor((x[i] - x0) * per_column)) == col; ++i) {
            if (std::isnan(y[i]))
                continue;
            if (i_first == last)
                i_first = i_min = i_max = i;
            if (y[i] < y[i_min])
                i_min = i;
            if (y[i] > y[i_max])
                i_max = i;
            i_last = i;
        }
        if (i_first == last)
            continue;
        std::size_t picks[4] = {i_first, std::min(i_min, i_max), std::max(i_min, i_max), i_last};
        std::size_t previous = last;
        for (std::size_t p : picks)
            if (p != previous) {
                out.append(QPointF(x[p], y[p]));
                previous = p;
            }
    }
    return out;
}

}  // namespace finlab
