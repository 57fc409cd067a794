#pragma once
// Reduces a long series to what a plot of `columns` pixel columns can show: in each column the
// first, minimum, maximum and last point, in index order. Every peak and the line's ends survive,
// so the drawn curve looks as the full data would, and an hour at 100 Hz becomes a few thousand
// points however long the history is. NaN points (e.g. cycle means before the first cycle) are
// left out.
#include <QList>
#include <QPointF>
#include <vector>

namespace finlab {

// Points of rows [first, last) of (x, y), decimated over [x0, x1] split into `columns` columns.
// With fewer rows than 4 * columns, the points are returned as they are.
QList<QPointF> decimatePerColumn(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                 std::size_t last, double x0, double x1, int columns);

}  // namespace finlab
