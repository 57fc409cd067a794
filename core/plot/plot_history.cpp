#include "plot/plot_history.h"

#include <algorithm>

#include "io/csv_table.h"
#include "io/sample_csv.h"

namespace finlab {

PlotHistory::PlotHistory(QStringList columns)
    : columns_(std::move(columns)), data_(columns_.size()), extremes_(columns_.size())
{
}

void PlotHistory::append(const std::vector<double>& row)
{
    for (std::size_t c = 0; c < data_.size(); ++c)
        data_[c].push_back(row[c]);
    if (rows() % MinMaxPyramid::kBlock == 0)  // a block just completed
        for (std::size_t c = 0; c < data_.size(); ++c)
            extremes_[c].update(data_[c]);
}

void PlotHistory::clear()
{
    for (auto& d : data_)
        d.clear();
    for (auto& e : extremes_)
        e.clear();
}

std::pair<std::size_t, std::size_t> PlotHistory::range(int x_column, double x0, double x1) const
{
    const auto& x = data_.at(x_column);
    const auto first = std::lower_bound(x.begin(), x.end(), x0);
    const auto last = std::upper_bound(first, x.end(), x1);
    return {static_cast<std::size_t>(first - x.begin()), static_cast<std::size_t>(last - x.begin())};
}

PlotHistory PlotHistory::forSamples() { return PlotHistory(sampleCsvColumns()); }

void PlotHistory::appendSample(const ProcessedSample& s)
{
    // Same order as sampleCsvColumns() and SampleCsvWriter::write.
    const Sample& r = s.raw;
    row_ = {r.t_s,         r.wrench[0],       r.wrench[1],       r.wrench[2],       r.wrench[3],
            r.wrench[4],   r.wrench[5],       r.theta_deg,       r.waveform.a_deg,  r.waveform.b_deg,
            r.waveform.f_hz, s.forward_N,     s.lateral_N,       s.forward_cycle_N, s.lateral_cycle_N};
    append(row_);
}

PlotHistory PlotHistory::fromTable(const CsvTable& table)
{
    PlotHistory h(table.columns);
    h.data_ = table.data;
    for (std::size_t c = 0; c < std::min(h.data_.size(), h.extremes_.size()); ++c)
        h.extremes_[c].update(h.data_[c]);
    return h;
}

}  // namespace finlab
