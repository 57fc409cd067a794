#include "plot/series_overlay.h"

#include <cmath>

namespace finlab {

PlotHistory overlaySeries(const QString& x_column, const std::vector<OverlaySeries>& series)
{
    QStringList columns{x_column};
    for (const OverlaySeries& s : series) columns << s.column;
    PlotHistory h(columns);
    std::vector<std::size_t> next(series.size(), 0);
    std::vector<double> row(columns.size(), NAN);
    for (;;) {
        int pick = -1;
        for (std::size_t k = 0; k < series.size(); ++k)
            if (next[k] < std::min(series[k].t.size(), series[k].y.size())
                && (pick < 0 || series[k].t[next[k]] < series[pick].t[next[pick]]))
                pick = int(k);
        if (pick < 0)
            break;
        std::fill(row.begin(), row.end(), NAN);
        row[0] = series[pick].t[next[pick]];
        row[pick + 1] = series[pick].y[next[pick]];
        h.append(row);
        ++next[pick];
    }
    return h;
}

}  // namespace finlab
