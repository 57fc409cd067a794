#pragma once
// The rig runs of the tuning panel side by side: a table of each run's controller, gains and
// tracking metrics (as `finlab track` reports them, computed by the core's TrackingRunner), and
// the reference with the measured cycle-mean force of every ticked run overlaid in one plot.
#include <QWidget>
#include <vector>

#include "plot/plot_history.h"
#include "tuning/tracking_run_record.h"

class QPushButton;
class QTableWidget;

namespace finlab::ui {

class PlotView;

class RunComparison : public QWidget {
    Q_OBJECT
public:
    enum Column { Name, Controller, Kp, Ki, Kd, Reference, Rmse, Iae, MaxError, RmseAfter, Saturated, ColumnCount };

    explicit RunComparison(QWidget* parent = nullptr);

    void addRun(TrackingRunRecord run);
    const std::vector<TrackingRunRecord>& runs() const { return runs_; }
    QTableWidget* table() const { return table_; }
    PlotView* overlayPlot() const { return plot_; }

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void fillRow(int row);
    void updateOverlay();
    void removeSelected();

    std::vector<TrackingRunRecord> runs_;
    QTableWidget* table_;
    PlotView* plot_;
    QPushButton* remove_;
    PlotHistory history_;
};

}  // namespace finlab::ui
