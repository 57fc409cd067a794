#include "plot/scatter_view.h"

#include <QScatterSeries>
#include <QValueAxis>

#include "io/csv_writer.h"
#include "plot/nice_axis.h"

namespace finlab::ui {

ScatterView::ScatterView(QWidget* parent) : ChartView(new QChart, parent)
{
    x_axis_ = new QValueAxis(this);
    y_axis_ = new QValueAxis(this);
    chart()->addAxis(x_axis_, Qt::AlignBottom);
    chart()->addAxis(y_axis_, Qt::AlignLeft);
}

void ScatterView::setAxisTitles(const QString& x, const QString& y)
{
    x_axis_->setTitleText(x);
    y_axis_->setTitleText(y);
}

void ScatterView::setRanges(double x0, double x1, double y0, double y1)
{
    x_axis_->setRange(x0, x1);
    y_axis_->setRange(y0, y1);
    // The bounds stay the plan's; the ticks go on round values inside them (five fixed ticks
    // over a of 15-65 deg read 15, 28, 40, 53, 65).
    applyRoundStepTicks(x_axis_);
    applyRoundStepTicks(y_axis_);
}

void ScatterView::setGroups(const QStringList& names, const QList<QList<QPointF>>& points)
{
    static const QColor colours[] = {QColor(40, 90, 170), QColor(200, 110, 30), QColor(60, 150, 60)};
    for (QScatterSeries* s : groups_) {
        chart()->removeSeries(s);
        delete s;
    }
    groups_.clear();
    for (qsizetype i = 0; i < names.size() && i < points.size(); ++i) {
        auto* s = new QScatterSeries(this);
        s->setName(names[i]);
        s->setMarkerSize(7);
        s->setColor(colours[i % 3]);
        s->setBorderColor(colours[i % 3].darker(130));
        s->replace(points[i]);
        chart()->addSeries(s);
        s->attachAxis(x_axis_);
        s->attachAxis(y_axis_);
        groups_.append(s);
    }
}

qsizetype ScatterView::pointCount() const
{
    qsizetype n = 0;
    for (const QScatterSeries* s : groups_)
        n += s->count();
    return n;
}

bool ScatterView::exportCsv(const QString& path, bool, QString* error) const
{
    CsvWriter csv;
    if (!csv.open(path, error))
        return false;
    csv.writeHeader({"group", x_axis_->titleText(), y_axis_->titleText()});
    for (qsizetype g = 0; g < groups_.size(); ++g)
        for (const QPointF& p : groups_[g]->points())
            csv.writeRow({static_cast<double>(g), p.x(), p.y()});
    return csv.close(error);
}

ChartView* ScatterView::cloneForExport() const
{
    auto* copy = new ScatterView;
    copy->setTitle(title());
    copy->setAxisTitles(x_axis_->titleText(), y_axis_->titleText());
    copy->setRanges(x_axis_->min(), x_axis_->max(), y_axis_->min(), y_axis_->max());
    QStringList names;
    QList<QList<QPointF>> points;
    for (const QScatterSeries* s : groups_) {
        names << s->name();
        points << s->points();
    }
    copy->setGroups(names, points);
    return copy;
}

}  // namespace finlab::ui
