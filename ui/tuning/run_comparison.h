#pragma once
// The rig runs of the tuning panel side by side: a table of each run's controller, gains and
// tracking metrics (as `finlab track` reports them, computed by the core's TrackingRunner), and
// the reference with the measured cycle-mean force of every ticked run overlaid in one plot.
// Every run that comes in is written at once into a session folder of its own under the sessions
// folder ("track-<time>", track.csv and metrics.json as `finlab track --out` writes them), so the
// Sessions browser and `finlab report` open it and closing the window loses nothing. *Save run…*
// writes the selected run into another folder.
#include <QWidget>
#include <functional>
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

    // Where new runs are saved: the window's sessions folder at the time a run comes in. Unset,
    // runs are only kept here (until saved by hand).
    void setSessionsFolder(std::function<QString()> sessions_folder);
    // Keeps the run and, with a sessions folder, saves it (unless it is saved already) into a
    // new session folder there.
    void addRun(TrackingRunRecord run);
    const std::vector<TrackingRunRecord>& runs() const { return runs_; }
    // Runs that are in no folder: no sessions folder was set, or saving failed.
    int unsavedRuns() const;
    // Run `index` into `dir` (created if needed; its track.csv and metrics.json are replaced).
    bool saveRun(std::size_t index, const QString& dir, QString* error);
    // Save run… once its folder is chosen: the selected run into `dir`, holding DIR.lock while
    // it writes. A folder another run is writing, or that holds another kind of session, is
    // refused on the status line; a tracking run's is replaced if the operator says so.
    void saveSelectedInto(const QString& dir);
    QString statusText() const;
    QTableWidget* table() const { return table_; }
    PlotView* overlayPlot() const { return plot_; }
    // The Controller column's words for a `finlab track --controller` name: "ff-pi" -> "FF-PI".
    static QString controllerTitle(const QString& controller);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void fillRow(int row);
    void translateRow(int row);  // the name, "(stopped)" and the tooltips, in the current language
    void updateOverlay();
    void removeSelected();
    void saveSelected();
    void updateButtons();

    std::function<QString()> sessions_folder_;
    std::vector<TrackingRunRecord> runs_;
    QTableWidget* table_;
    PlotView* plot_;
    QPushButton* remove_;
    QPushButton* save_;
    QLabel* status_;
    PlotHistory history_;
};

}  // namespace finlab::ui
