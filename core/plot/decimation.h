#pragma once
// Reduces a long series to what a plot of `columns` pixel columns can show: in each column the
// first, minimum, maximum and last point, in index order. Every peak and the line's ends survive,
// so the drawn curve looks as the full data would, and an hour at 100 Hz becomes a few thousand
// points however long the history is. NaN points (e.g. cycle means before the first cycle) are
// left out.
//
// With the column's MinMaxPyramid, a pixel column's rows are found by bisection and its extremes
// by the pyramid, so the cost follows the pixel columns, not the rows: the same points as the
// scan, an hour of history as cheap to draw as a minute.
#include <QList>
#include <QPointF>
#include <vector>

#include "plot/minmax_pyramid.h"

namespace finlab {

// Points of rows [first, last) of (x, y), decimated over [x0, x1] split into `columns` columns.
// With fewer rows than 4 * columns, the points are returned as they are. `y_extremes`, when
// given, must index `y` (PlotHistory keeps one per column); the result is the same without it.
QList<QPointF> decimatePerColumn(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                 std::size_t last, double x0, double x1, int columns,
                                 const MinMaxPyramid* y_extremes = nullptr);

}  // namespace finlab
