#pragma once
// Several time series with their own sample times in one PlotHistory, so one plot can overlay
// them (runs of different controllers, each sampled when its rig delivered): the rows of all
// series merged in time order, each row holding one series' value and NaN in the others'
// columns. The plots leave NaN out, so every series is drawn through its own points only.
#include <QString>
#include <vector>

#include "plot/plot_history.h"

namespace finlab {

struct OverlaySeries {
    QString column;
    std::vector<double> t, y;  // t non-decreasing
};

PlotHistory overlaySeries(const QString& x_column, const std::vector<OverlaySeries>& series);

}  // namespace finlab
