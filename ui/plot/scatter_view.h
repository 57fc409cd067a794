#pragma once
// Points without a time axis: the tests a sweep plans over the a-f plane. One scatter series
// per group (e.g. tests already done and tests to come), fixed axis ranges.
#include <QList>
#include <QPointF>

#include "plot/chart_view.h"

class QScatterSeries;
class QValueAxis;

namespace finlab::ui {

class ScatterView : public ChartView {
    Q_OBJECT
public:
    explicit ScatterView(QWidget* parent = nullptr);

    void setAxisTitles(const QString& x, const QString& y);
    void setRanges(double x0, double x1, double y0, double y1);
    // Replaces the groups; each gets its own colour and legend entry.
    void setGroups(const QStringList& names, const QList<QList<QPointF>>& points);
    qsizetype pointCount() const;

    void refresh() override {}
    bool exportCsv(const QString& path, bool visible_only, QString* error) const override;
    ChartView* cloneForExport() const override;

private:
    QList<QScatterSeries*> groups_;
    QValueAxis* x_axis_;
    QValueAxis* y_axis_;
};

}  // namespace finlab::ui
