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

// A hole in the rig's samples worth breaking a line at: more than a lost frame or a stall of the
// stream (whose frames keep their times), less than a tare or an outage (at least 0.2 s).
inline constexpr double kSampleGapS = 0.25;

// The same points, split into the runs a plot draws as one line each: a new run starts where two
// consecutive non-NaN rows are more than `gap` apart in x (a tare or an outage left no samples),
// so no line is drawn across missing data. A gap narrower than a pixel column cannot show and is
// not looked for. No runs when there are no points.
QList<QList<QPointF>> decimateInRuns(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                                     std::size_t last, double x0, double x1, int columns, double gap,
                                     const MinMaxPyramid* y_extremes = nullptr);

}  // namespace finlab
