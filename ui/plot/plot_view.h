#pragma once
// A time-series plot of history columns: follows the latest samples over a time window (5 s to
// the whole history), or holds still when paused, zoomed or panned; two cursors; statistics of
// the visible window. The history is decimated per pixel column before QXYSeries::replace().
// Where the samples have a gap wider than setGapSeconds() (a tare, an outage), the line breaks:
// each run of samples is its own series of the same colour, the first one in the legend.
//
// Mouse: wheel zooms the time axis about the pointer, drag pans, click puts cursor 1,
// shift+click cursor 2. Keys: +/- zoom, left/right pan, Home follows the latest data again.
#include <QList>
#include <QPointF>
#include <limits>
#include <optional>

#include "plot/chart_view.h"
#include "plot/decimation.h"  // kSampleGapS
#include "signal/running_stats.h"

class QLineSeries;
class QValueAxis;

namespace finlab::ui {

// The time of the newest row of a samples history (its t_s), -infinity when it has none.
double lastSampleTime(const PlotHistory& history);

struct SeriesSpec {
    QString column;  // column name in the history
    QString label;   // legend text
};

struct SeriesReadout {
    QString label;
    RunningStats stats;  // of the visible window
    double at_cursor[2];  // NaN when the cursor is unset or outside the data
};

class PlotView : public ChartView {
    Q_OBJECT
public:
    explicit PlotView(QWidget* parent = nullptr);

    void setSource(const PlotHistory* history, const QString& x_column, const QList<SeriesSpec>& series);
    void setAxisTitles(const QString& x, const QString& y);
    const QList<SeriesSpec>& series() const { return specs_; }
    void setSeriesLabels(const QStringList& labels);

    // Seconds of the latest data shown; 0 shows the whole history.
    void setWindowSeconds(double seconds);
    // Rows before x are not drawn, counted or exported (an experiment's plot shows the run, not
    // the live view before it); -infinity, the default, shows them all.
    void setEarliestX(double x);
    double windowSeconds() const { return window_s_; }
    void setPaused(bool paused);
    bool isPaused() const { return paused_; }
    // Zoom the x range by `factor` (< 1 zooms in) about x = `centre` (the middle when unset).
    void zoomBy(double factor, std::optional<double> centre = std::nullopt);
    // Pan by a fraction of the visible width (positive: later).
    void panBy(double fraction);
    // Follow the latest data again over the window length.
    void resetView();
    bool isFollowing() const { return !paused_ && !manual_; }

    QPair<double, double> visibleRange() const { return {x0_, x1_}; }
    void setCursor(int index, double x);
    void clearCursors();
    std::optional<double> cursor(int index) const { return cursors_[index]; }
    QList<SeriesReadout> readout() const;

    // Points handed to each series at the last refresh (after decimation), and the runs they
    // were drawn in (more than one where the data has gaps).
    QList<qsizetype> drawnPointCounts() const;
    QList<qsizetype> drawnRunCounts() const;
    // Rows further apart than this in x are not joined by the line (default: always joined;
    // the live views of the rig's samples use kSampleGapS).
    void setGapSeconds(double gap_s);

    void refresh() override;
    // The next refresh redraws even if nothing seems to have changed (e.g. the history was replaced).
    void invalidate() { dirty_ = true; }
    bool exportCsv(const QString& path, bool visible_only, QString* error) const override;
    ChartView* cloneForExport() const override;

signals:
    void viewChanged();

protected:
    void wheelEvent(QWheelEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    double xAtPixel(double px) const;
    void computeRange();
    void updateCursorLines(double y0, double y1);
    void showRuns(int series, const QList<QList<QPointF>>& runs);
    void raiseCursorLines();

    const PlotHistory* history_ = nullptr;
    QString x_column_;
    QList<SeriesSpec> specs_;
    QList<QLineSeries*> lines_;  // each series' first run, the one in the legend
    QList<QList<QLineSeries*>> more_runs_;  // each series' further runs, made as gaps need them
    double gap_ = std::numeric_limits<double>::infinity();
    QLineSeries* cursor_lines_[2] = {nullptr, nullptr};
    QValueAxis* x_axis_;
    QValueAxis* y_axis_;
    double window_s_ = 10.0;
    double earliest_x_ = -std::numeric_limits<double>::infinity();
    std::pair<std::size_t, std::size_t> shownRows(int x_column) const;  // of [x0_, x1_], from earliest_x_
    bool paused_ = false;
    bool manual_ = false;
    double x0_ = 0.0, x1_ = 1.0;
    std::optional<double> cursors_[2];
    QPointF press_pos_;
    double press_x0_ = 0.0, press_x1_ = 0.0;
    bool dragging_ = false;
    bool pressed_ = false;
    // What the last refresh drew, to skip refreshes that would draw the same.
    bool dirty_ = true;
    std::size_t drawn_rows_ = 0;
    double drawn_x0_ = 0.0, drawn_x1_ = 0.0;
    int drawn_columns_ = 0;
    int drawn_plot_height_ = 0;
};

}  // namespace finlab::ui
