#pragma once
// The central area: the live plots (raw forces, raw torques, forward and lateral force with
// their cycle means, commanded angle) over one shared time window, with pause, view reset and
// export. The polar view of the cycle-mean force lives in its own dock but follows the same
// window. One plot is "active" (last clicked): the statistics panel and exports use it.
#include <QWidget>

#include "plot/plot_view.h"
#include "plot/polar_view.h"

class QComboBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace finlab::ui {

class PlotsPanel : public QWidget {
    Q_OBJECT
public:
    PlotsPanel(const PlotHistory* history, PolarView* polar, QWidget* parent = nullptr);

    QList<PlotView*> plots() const { return plots_; }
    PlotView* forcesPlot() const { return plots_[0]; }
    PlotView* torquesPlot() const { return plots_[1]; }
    PlotView* thrustPlot() const { return plots_[2]; }
    PlotView* anglePlot() const { return plots_[3]; }
    ChartView* activeView() const { return active_; }
    void setActiveView(ChartView* view);

    // Seconds shown (0: whole history), as offered by the window box.
    void setWindowSeconds(double seconds);
    double windowSeconds() const;
    void setPaused(bool paused);
    bool isPaused() const;
    void resetViews();

    // Called by the window's refresh timer.
    void refresh();

signals:
    void activeViewChanged(finlab::ui::ChartView* view);
    void exportImageRequested();
    void exportDataRequested();

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();

    QList<PlotView*> plots_;
    PolarView* polar_;
    ChartView* active_ = nullptr;
    QLabel* window_label_;
    QComboBox* window_box_;
    QPushButton* pause_;
    QPushButton* reset_;
    QPushButton* export_image_;
    QPushButton* export_data_;
    QLabel* hint_;
};

}  // namespace finlab::ui
