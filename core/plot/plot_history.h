#pragma once
// The whole history behind the live plots and the headless `finlab plot`: named columns of
// doubles sharing one row index, appended as samples arrive and never trimmed (an hour at
// 100 Hz with the 15 sample columns is about 43 MB, plus about 1 byte per value for the min/max
// pyramids that keep a plot of the whole history cheap). Rows are ordered by the x column (time).
#include <QStringList>
#include <utility>
#include <vector>

#include "plot/minmax_pyramid.h"
#include "rig/sample.h"

namespace finlab {

struct CsvTable;

class PlotHistory {
public:
    explicit PlotHistory(QStringList columns = {});

    const QStringList& columns() const { return columns_; }
    int column(const QString& name) const { return columns_.indexOf(name); }
    std::size_t rows() const { return data_.empty() ? 0 : data_.front().size(); }
    const std::vector<double>& values(int column) const { return data_.at(column); }
    // Where the extremes of a column lie, for decimatePerColumn.
    const MinMaxPyramid& extremes(int column) const { return extremes_.at(column); }

    // row.size() must equal columns().size().
    void append(const std::vector<double>& row);
    void clear();

    // Rows [first, last) whose x lies in [x0, x1], found by bisection (x is non-decreasing).
    std::pair<std::size_t, std::size_t> range(int x_column, double x0, double x1) const;

    // The columns of the samples CSV, filled from samples as they arrive.
    static PlotHistory forSamples();
    void appendSample(const ProcessedSample& s);
    // A whole CSV table (e.g. a recorded session), columns as in the file.
    static PlotHistory fromTable(const CsvTable& table);

private:
    QStringList columns_;
    std::vector<std::vector<double>> data_;
    std::vector<MinMaxPyramid> extremes_;  // one per column, kept up to date by append()
    std::vector<double> row_;
};

}  // namespace finlab
