#pragma once
// The data of a chart that is not a live history: lines through (x, y) points, or bars over
// named categories. Built by core (e.g. a session report) and drawn by ui/plot/DataChartView.
#include <QString>
#include <QStringList>
#include <vector>

namespace finlab {

struct ChartSeries {
    QString label;
    std::vector<double> x;  // Lines: x of each point; Bars: unused
    std::vector<double> y;  // Lines: y of each point; Bars: one value per category
    // Lines: the points where a new run starts, in increasing order; the line is not drawn from
    // the point before (the data has a hole there).
    std::vector<std::size_t> run_starts;
};

struct ChartData {
    enum class Kind { Lines, Bars };
    Kind kind = Kind::Lines;
    QString title;
    QString x_title;
    QString y_title;
    QStringList categories;  // Bars only
    std::vector<ChartSeries> series;
    bool markers = false;    // Lines: mark each point (few points, e.g. one per test)
};

}  // namespace finlab
