#include "plot/plot_view.h"

#include <QColor>
#include <QKeyEvent>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "io/csv_writer.h"
#include "plot/decimation.h"
#include "plot/nice_axis.h"
#include "plot/plot_history.h"
#include "plot/window_stats.h"

namespace finlab::ui {

PlotView::PlotView(QWidget* parent) : ChartView(new QChart, parent)
{
    x_axis_ = new QValueAxis(this);
    y_axis_ = new QValueAxis(this);
    chart()->addAxis(x_axis_, Qt::AlignBottom);
    chart()->addAxis(y_axis_, Qt::AlignLeft);
    for (auto*& line : cursor_lines_) {
        line = new QLineSeries(this);
        line->setUseOpenGL(false);
        QPen pen(Qt::darkGray, 1.0, Qt::DashLine);
        line->setPen(pen);
        chart()->addSeries(line);
        line->attachAxis(x_axis_);
        line->attachAxis(y_axis_);
    }
    raiseCursorLines();  // out of the legend before any source is set
}

void PlotView::resizeEvent(QResizeEvent* e)
{
    ChartView::resizeEvent(e);
    // A plot that is not live (a fitted model, a finished run) is drawn again at its new size:
    // its points are decimated for its width and its ticks chosen for its height. Queued, after
    // the chart has laid itself out. Not on every change of the plot area: a refresh's new tick
    // labels move it by a few pixels, and the next refresh's labels could move it back.
    QMetaObject::invokeMethod(this, [this] { refresh(); }, Qt::QueuedConnection);
}

void PlotView::setSource(const PlotHistory* history, const QString& x_column, const QList<SeriesSpec>& series)
{
    dirty_ = true;
    history_ = history;
    x_column_ = x_column;
    specs_ = series;
    for (QLineSeries* line : lines_) {
        chart()->removeSeries(line);
        delete line;
    }
    for (const QList<QLineSeries*>& runs : more_runs_)
        for (QLineSeries* line : runs) {
            chart()->removeSeries(line);
            delete line;
        }
    lines_.clear();
    more_runs_ = QList<QList<QLineSeries*>>(series.size());
    // The chart's theme has five colours and would give a sixth series the first one's: from the
    // sixth on, colours of their own (the rest of the usual ten-colour categorical palette).
    static const QColor more_colours[] = {QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127),
                                          QColor(188, 189, 34), QColor(23, 190, 207)};
    for (const SeriesSpec& s : series) {
        auto* line = new QLineSeries(this);
        line->setUseOpenGL(false);  // offscreen and Xvfb have no GL; the decimated series are small anyway
        line->setName(s.label);
        chart()->addSeries(line);
        if (lines_.size() >= 5)
            line->setColor(more_colours[(lines_.size() - 5) % 5]);
        line->attachAxis(x_axis_);
        line->attachAxis(y_axis_);
        lines_.append(line);
    }
    raiseCursorLines();
}

void PlotView::raiseCursorLines()
{
    // On top of every series and out of the legend.
    for (QLineSeries* line : cursor_lines_) {
        chart()->removeSeries(line);
        chart()->addSeries(line);
        line->attachAxis(x_axis_);
        line->attachAxis(y_axis_);
        chart()->legend()->markers(line).value(0)->setVisible(false);
    }
}

void PlotView::setSeriesLabels(const QStringList& labels)
{
    for (int i = 0; i < specs_.size() && i < labels.size(); ++i) {
        specs_[i].label = labels[i];
        lines_[i]->setName(labels[i]);
        for (QLineSeries* line : more_runs_[i])
            line->setName(labels[i]);
    }
}

void PlotView::setAxisTitles(const QString& x, const QString& y)
{
    x_axis_->setTitleText(x);
    y_axis_->setTitleText(y);
}

void PlotView::setWindowSeconds(double seconds)
{
    dirty_ = true;
    window_s_ = std::max(0.0, seconds);
    manual_ = false;
    refresh();
}

void PlotView::setPaused(bool paused)
{
    dirty_ = true;
    paused_ = paused;
    if (!paused)
        manual_ = false;
    refresh();
}

void PlotView::zoomBy(double factor, std::optional<double> centre)
{
    const double c = centre.value_or((x0_ + x1_) / 2.0);
    const double width = std::max((x1_ - x0_) * factor, 1e-3);
    const double left_share = x1_ > x0_ ? (c - x0_) / (x1_ - x0_) : 0.5;
    x0_ = c - width * left_share;
    x1_ = x0_ + width;
    manual_ = true;
    refresh();
}

void PlotView::panBy(double fraction)
{
    const double dx = (x1_ - x0_) * fraction;
    x0_ += dx;
    x1_ += dx;
    manual_ = true;
    refresh();
}

void PlotView::resetView()
{
    dirty_ = true;
    manual_ = false;
    paused_ = false;
    refresh();
}

void PlotView::setCursor(int index, double x)
{
    dirty_ = true;
    cursors_[index] = x;
    refresh();
}

void PlotView::clearCursors()
{
    dirty_ = true;
    cursors_[0].reset();
    cursors_[1].reset();
    refresh();
}

double lastSampleTime(const PlotHistory& history)
{
    const int t = history.column(QStringLiteral("t_s"));
    return t >= 0 && history.rows() > 0 ? history.values(t).back() : -std::numeric_limits<double>::infinity();
}

void PlotView::setEarliestX(double x)
{
    earliest_x_ = x;
    dirty_ = true;
    refresh();
}

std::pair<std::size_t, std::size_t> PlotView::shownRows(int x_column) const
{
    return history_->range(x_column, std::max(x0_, earliest_x_), x1_);
}

void PlotView::computeRange()
{
    if (!history_ || manual_ || paused_)
        return;
    const int xc = history_->column(x_column_);
    if (xc < 0 || history_->rows() == 0) {
        x0_ = 0.0;
        x1_ = std::max(window_s_, 1.0);
        return;
    }
    const auto& x = history_->values(xc);
    const double last = x.back();
    const double front = std::max(x.front(), std::min(earliest_x_, last));
    if (window_s_ <= 0.0) {
        x0_ = front;
        x1_ = std::max(last, x0_ + 1e-3);
    } else {
        x1_ = std::max(last, front + window_s_);
        // (front + window) - window can round below front: the axis never starts before it.
        x0_ = std::max(front, x1_ - window_s_);
    }
}

void PlotView::refresh()
{
    computeRange();
    const std::size_t rows = history_ ? history_->rows() : 0;
    const int pixel_columns = std::max(16, static_cast<int>(chart()->plotArea().width()));
    const int plot_height = static_cast<int>(chart()->plotArea().height());
    // Nothing new to draw: same rows, same range, same size (the usual case when paused).
    if (!dirty_ && rows == drawn_rows_ && x0_ == drawn_x0_ && x1_ == drawn_x1_ && pixel_columns == drawn_columns_
        && plot_height == drawn_plot_height_)
        return;
    dirty_ = false;
    drawn_rows_ = rows;
    drawn_x0_ = x0_;
    drawn_x1_ = x1_;
    drawn_columns_ = pixel_columns;
    drawn_plot_height_ = plot_height;
    x_axis_->setRange(x0_, x1_);
    applyRoundStepTicks(x_axis_);  // round times that scroll with the data
    double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
    const int xc = history_ ? history_->column(x_column_) : -1;
    for (int i = 0; i < lines_.size(); ++i) {
        const int yc = history_ ? history_->column(specs_[i].column) : -1;
        QList<QList<QPointF>> runs;
        if (xc >= 0 && yc >= 0) {
            const auto [first, last] = shownRows(xc);
            // One point either side keeps the line running to the plot's edges (not before the
            // earliest row shown).
            const std::size_t from = first > 0 && history_->values(xc)[first - 1] >= earliest_x_ ? first - 1 : first;
            const std::size_t to = std::min(last + 1, rows);
            runs = decimateInRuns(history_->values(xc), history_->values(yc), from, to, x0_, x1_, pixel_columns, gap_,
                                  &history_->extremes(yc));
            // Each column's min and max survive decimation, so the points give the data's y range.
            for (const QList<QPointF>& run : runs)
                for (const QPointF& p : run)
                    if (p.x() >= x0_ && p.x() <= x1_) {
                        y0 = std::min(y0, p.y());
                        y1 = std::max(y1, p.y());
                    }
        }
        showRuns(i, runs);
    }
    if (!(y1 >= y0)) {
        y0 = -1.0;
        y1 = 1.0;
    }
    const double pad = std::max((y1 - y0) * 0.05, 1e-3);
    y_axis_->setRange(y0 - pad, y1 + pad);
    // Round tick labels, as many as its height shows; widens the range a little.
    applyNiceTicks(y_axis_, niceTicksFitting(y_axis_, chart()->plotArea().height()));
    updateCursorLines(y_axis_->min(), y_axis_->max());
    emit viewChanged();
}

void PlotView::showRuns(int series, const QList<QList<QPointF>>& runs)
{
    QList<QLineSeries*>& more = more_runs_[series];
    const bool adding = more.size() + 1 < runs.size();
    while (more.size() + 1 < runs.size()) {
        auto* line = new QLineSeries(this);
        line->setUseOpenGL(false);
        line->setName(lines_[series]->name());
        line->setPen(lines_[series]->pen());
        chart()->addSeries(line);
        line->attachAxis(x_axis_);
        line->attachAxis(y_axis_);
        chart()->legend()->markers(line).value(0)->setVisible(false);
        more.append(line);
    }
    if (adding)
        raiseCursorLines();
    lines_[series]->replace(runs.isEmpty() ? QList<QPointF>() : runs.front());
    for (int k = 0; k < more.size(); ++k)
        if (k + 1 < runs.size())
            more[k]->replace(runs[k + 1]);
        else if (more[k]->count() > 0)
            more[k]->clear();
}

void PlotView::setGapSeconds(double gap_s)
{
    gap_ = gap_s > 0.0 ? gap_s : std::numeric_limits<double>::infinity();
    dirty_ = true;
}

void PlotView::updateCursorLines(double y0, double y1)
{
    for (int c = 0; c < 2; ++c) {
        QList<QPointF> pts;
        if (cursors_[c])
            pts = {QPointF(*cursors_[c], y0), QPointF(*cursors_[c], y1)};
        cursor_lines_[c]->replace(pts);
    }
}

QList<SeriesReadout> PlotView::readout() const
{
    QList<SeriesReadout> out;
    const int xc = history_ ? history_->column(x_column_) : -1;
    for (const SeriesSpec& spec : specs_) {
        SeriesReadout r{spec.label, {}, {NAN, NAN}};
        const int yc = history_ ? history_->column(spec.column) : -1;
        if (xc >= 0 && yc >= 0) {
            const auto [first, last] = shownRows(xc);
            r.stats = windowStats(history_->values(yc), first, last);
            for (int c = 0; c < 2; ++c)
                if (cursors_[c])
                    r.at_cursor[c] = valueAt(history_->values(xc), history_->values(yc), *cursors_[c]);
        }
        out.append(r);
    }
    return out;
}

QList<qsizetype> PlotView::drawnPointCounts() const
{
    QList<qsizetype> n;
    for (int i = 0; i < lines_.size(); ++i) {
        qsizetype points = lines_[i]->count();
        for (const QLineSeries* line : more_runs_[i])
            points += line->count();
        n.append(points);
    }
    return n;
}

QList<qsizetype> PlotView::drawnRunCounts() const
{
    // Every run has points (decimateInRuns starts one only to append to it), so the series
    // holding points are the runs drawn.
    QList<qsizetype> n;
    for (int i = 0; i < lines_.size(); ++i) {
        qsizetype runs = lines_[i]->count() > 0 ? 1 : 0;
        for (const QLineSeries* line : more_runs_[i])
            runs += line->count() > 0 ? 1 : 0;
        n.append(runs);
    }
    return n;
}

bool PlotView::exportCsv(const QString& path, bool visible_only, QString* error) const
{
    const int xc = history_ ? history_->column(x_column_) : -1;
    if (xc < 0) {
        *error = tr("%1: the plot has no data").arg(path);
        return false;
    }
    CsvWriter csv;
    if (!csv.open(path, error))
        return false;
    csv.writeMeta(QStringLiteral("plot"), title());
    csv.writeMeta(QStringLiteral("range"), visible_only ? QStringLiteral("%1 .. %2").arg(x0_).arg(x1_) : QStringLiteral("all"));
    QStringList header{x_column_};
    QList<int> columns{xc};
    for (const SeriesSpec& s : specs_)
        if (history_->column(s.column) >= 0) {
            header << s.column;
            columns << history_->column(s.column);
        }
    csv.writeHeader(header);
    const auto [first, last] = visible_only ? shownRows(xc)
                                            : std::pair<std::size_t, std::size_t>{0, history_->rows()};
    std::vector<double> row(columns.size());
    for (std::size_t i = first; i < last; ++i) {
        for (int c = 0; c < columns.size(); ++c)
            row[c] = history_->values(columns[c])[i];
        csv.writeRow(row);
    }
    return csv.close(error);
}

ChartView* PlotView::cloneForExport() const
{
    auto* copy = new PlotView;
    copy->setSource(history_, x_column_, specs_);
    copy->setAxisTitles(x_axis_->titleText(), y_axis_->titleText());
    copy->setTitle(title());
    copy->window_s_ = window_s_;
    copy->earliest_x_ = earliest_x_;
    copy->x0_ = x0_;
    copy->x1_ = x1_;
    copy->manual_ = true;  // the picture shows what is on screen now
    copy->cursors_[0] = cursors_[0];
    copy->cursors_[1] = cursors_[1];
    copy->gap_ = gap_;
    for (int i = 0; i < lines_.size(); ++i)
        copy->lines_[i]->setPen(lines_[i]->pen());
    return copy;
}

double PlotView::xAtPixel(double px) const
{
    const QRectF area = chart()->plotArea();
    if (area.width() <= 0)
        return x0_;
    return x0_ + (px - area.left()) / area.width() * (x1_ - x0_);
}

void PlotView::wheelEvent(QWheelEvent* e)
{
    const double steps = e->angleDelta().y() / 120.0;
    if (steps != 0.0)
        zoomBy(std::pow(0.8, steps), xAtPixel(e->position().x()));
    e->accept();
}

void PlotView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() != Qt::LeftButton)
        return ChartView::mousePressEvent(e);
    setFocus(Qt::MouseFocusReason);
    emit activated(this);
    pressed_ = true;
    dragging_ = false;
    press_pos_ = e->position();
    press_x0_ = x0_;
    press_x1_ = x1_;
    e->accept();
}

void PlotView::mouseMoveEvent(QMouseEvent* e)
{
    if (!pressed_)
        return ChartView::mouseMoveEvent(e);
    const double dx_px = e->position().x() - press_pos_.x();
    if (std::abs(dx_px) > 3)
        dragging_ = true;
    if (dragging_) {
        const double width = chart()->plotArea().width();
        const double dx = width > 0 ? -dx_px / width * (press_x1_ - press_x0_) : 0.0;
        x0_ = press_x0_ + dx;
        x1_ = press_x1_ + dx;
        manual_ = true;
        refresh();
    }
    e->accept();
}

void PlotView::mouseReleaseEvent(QMouseEvent* e)
{
    if (!pressed_ || e->button() != Qt::LeftButton)
        return ChartView::mouseReleaseEvent(e);
    pressed_ = false;
    if (!dragging_)
        setCursor(e->modifiers() & Qt::ShiftModifier ? 1 : 0, xAtPixel(e->position().x()));
    e->accept();
}

void PlotView::keyPressEvent(QKeyEvent* e)
{
    switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(0.5); break;
    case Qt::Key_Minus: zoomBy(2.0); break;
    case Qt::Key_Left: panBy(-0.25); break;
    case Qt::Key_Right: panBy(0.25); break;
    case Qt::Key_Home: resetView(); break;
    default: return ChartView::keyPressEvent(e);
    }
    e->accept();
}

}  // namespace finlab::ui
