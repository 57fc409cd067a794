#pragma once
// A chart of fixed data (core/plot/chart_data.h): lines through points, or grouped bars over
// categories. For results rather than live histories: a sweep's force against f, the fin table.
#include "plot/chart_data.h"
#include "plot/chart_view.h"

namespace finlab::ui {

class DataChartView : public ChartView {
    Q_OBJECT
public:
    explicit DataChartView(QWidget* parent = nullptr);

    void setData(const ChartData& data);
    const ChartData& data() const { return data_; }

    void refresh() override {}  // the data changes only through setData
    // Lines: one x, y column pair per series; bars: category, then one column per series.
    bool exportCsv(const QString& path, bool visible_only, QString* error) const override;
    ChartView* cloneForExport() const override;

private:
    ChartData data_;
};

}  // namespace finlab::ui
