#include "plot/data_chart_view.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "io/csv_writer.h"
#include "plot/nice_axis.h"

namespace finlab::ui {

DataChartView::DataChartView(QWidget* parent) : ChartView(new QChart, parent)
{
    setRenderHint(QPainter::Antialiasing, true);  // few points: antialiasing costs nothing here
}

void DataChartView::setData(const ChartData& data)
{
    data_ = data;
    QChart* c = chart();
    c->removeAllSeries();
    for (QAbstractAxis* axis : c->axes())
        c->removeAxis(axis), delete axis;
    c->setTitle(data.title);
    c->legend()->setVisible(data.series.size() > 1);

    auto* y_axis = new QValueAxis;
    y_axis->setTitleText(data.y_title);
    double y_min = 0.0, y_max = 0.0;  // bars and forces read best from a zero baseline
    for (const ChartSeries& s : data.series)
        for (double v : s.y)
            if (std::isfinite(v))
                y_min = std::min(y_min, v), y_max = std::max(y_max, v);
    const double pad = 0.08 * std::max(1e-9, y_max - y_min);
    y_axis->setRange(y_min < 0.0 ? y_min - pad : 0.0, y_max + pad);
    applyNiceTicks(y_axis);
    c->addAxis(y_axis, Qt::AlignLeft);

    if (data.kind == ChartData::Kind::Bars) {
        auto* bars = new QBarSeries;
        for (const ChartSeries& s : data.series) {
            auto* set = new QBarSet(s.label);
            for (double v : s.y)
                set->append(std::isfinite(v) ? v : 0.0);
            bars->append(set);
        }
        c->addSeries(bars);
        auto* x_axis = new QBarCategoryAxis;
        x_axis->append(data.categories);
        x_axis->setTitleText(data.x_title);
        if (data.categories.size() > 4)
            x_axis->setLabelsAngle(-20);  // long names (the fins') side by side stay readable
        c->addAxis(x_axis, Qt::AlignBottom);
        bars->attachAxis(x_axis);
        bars->attachAxis(y_axis);
        return;
    }
    auto* x_axis = new QValueAxis;
    x_axis->setTitleText(data.x_title);
    double x_min = INFINITY, x_max = -INFINITY;
    // One QLineSeries per run (Qt Charts cannot break a line): each series' first run is added
    // before any further run, so the theme's colours go to the series, and the further runs take
    // their series' pen, out of the legend.
    std::vector<std::vector<QList<QPointF>>> runs(data.series.size());
    for (std::size_t k = 0; k < data.series.size(); ++k) {
        const ChartSeries& s = data.series[k];
        runs[k].emplace_back();
        auto next_start = s.run_starts.begin();
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            if (next_start != s.run_starts.end() && *next_start == i) {
                ++next_start;
                if (!runs[k].back().isEmpty())
                    runs[k].emplace_back();
            }
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
                runs[k].back().append(QPointF(s.x[i], s.y[i]));
                x_min = std::min(x_min, s.x[i]);
                x_max = std::max(x_max, s.x[i]);
            }
        }
    }
    std::vector<QLineSeries*> firsts;
    for (std::size_t k = 0; k < data.series.size(); ++k) {
        auto* line = new QLineSeries;
        line->setName(data.series[k].label);
        line->setPointsVisible(data.markers);
        line->append(runs[k].front());
        c->addSeries(line);
        firsts.push_back(line);
    }
    for (std::size_t k = 0; k < data.series.size(); ++k)
        for (std::size_t r = 1; r < runs[k].size(); ++r) {
            auto* line = new QLineSeries;
            line->setName(data.series[k].label);
            line->setPointsVisible(data.markers);
            line->append(runs[k][r]);
            c->addSeries(line);
            line->setPen(firsts[k]->pen());
            c->legend()->markers(line).value(0)->setVisible(false);
        }
    if (x_min < x_max)
        x_axis->setRange(x_min, x_max);
    c->addAxis(x_axis, Qt::AlignBottom);
    for (QAbstractSeries* s : c->series()) {
        s->attachAxis(x_axis);
        s->attachAxis(y_axis);
    }
}

bool DataChartView::exportCsv(const QString& path, bool, QString* error) const
{
    CsvWriter csv;
    if (!csv.open(path, error))
        return false;
    csv.writeMeta(QStringLiteral("plot"), data_.title);
    if (data_.kind == ChartData::Kind::Bars) {
        // Categories are text: they go into a metadata line, in the order of the rows.
        csv.writeMeta(QStringLiteral("categories"), data_.categories.join(QStringLiteral(" | ")));
        QStringList columns{"category_index"};
        for (const ChartSeries& s : data_.series)
            columns << s.label;
        csv.writeHeader(columns);
        for (qsizetype i = 0; i < data_.categories.size(); ++i) {
            std::vector<double> row{static_cast<double>(i)};
            for (const ChartSeries& s : data_.series)
                row.push_back(std::size_t(i) < s.y.size() ? s.y[std::size_t(i)] : NAN);
            csv.writeRow(row);
        }
        return csv.close(error);
    }
    QStringList columns;
    std::size_t rows = 0;
    for (const ChartSeries& s : data_.series) {
        columns << s.label + " " + data_.x_title << s.label + " " + data_.y_title;
        rows = std::max(rows, s.x.size());
    }
    csv.writeHeader(columns);
    for (std::size_t i = 0; i < rows; ++i) {
        std::vector<double> row;
        for (const ChartSeries& s : data_.series) {
            row.push_back(i < s.x.size() ? s.x[i] : NAN);
            row.push_back(i < s.y.size() ? s.y[i] : NAN);
        }
        csv.writeRow(row);
    }
    return csv.close(error);
}

ChartView* DataChartView::cloneForExport() const
{
    auto* copy = new DataChartView;
    copy->setData(data_);
    return copy;
}

}  // namespace finlab::ui
