#pragma once
// The rig runs of the tuning panel side by side: a table of each run's controller, gains and
// tracking metrics (as `finlab track` reports them, computed by the core's TrackingRunner), and
// the reference with the measured cycle-mean force of every ticked run overlaid in one plot.
// *Save run…* writes the selected run into a folder as `finlab track --out` does (track.csv and
// metrics.json), so the Sessions browser and `finlab report` open it.
#include <QWidget>
#include <vector>

#include "plot/plot_history.h"
#include "tuning/tracking_run_record.h"

class QLabel;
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
    // Run `index` into `dir` (created if needed; its track.csv and metrics.json are replaced).
    bool saveRun(std::size_t index, const QString& dir, QString* error) const;
    QTableWidget* table() const { return table_; }
    PlotView* overlayPlot() const { return plot_; }

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void fillRow(int row);
    void updateOverlay();
    void removeSelected();
    void saveSelected();
    void updateButtons();

    std::vector<TrackingRunRecord> runs_;
    QTableWidget* table_;
    PlotView* plot_;
    QPushButton* remove_;
    QPushButton* save_;
    QLabel* status_;
    PlotHistory history_;
};

}  // namespace finlab::ui
