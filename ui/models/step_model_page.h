#pragma once
// The dynamic model of a step session: K e^(-L s) / (tau s + 1) fitted by core/identification to
// the session's samples.csv exactly as `finlab fit-step` does, with K, tau, L and their standard
// errors, the step data against the fitted response, and the input. "Save model" writes the
// fit-step JSON into the session; "Tune this model" hands it to the tuning panel.
#include <QWidget>

#include "identification/fopdt_fit.h"
#include "plot/plot_history.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace finlab::ui {

class PlotView;

class StepModelPage : public QWidget {
    Q_OBJECT
public:
    explicit StepModelPage(QWidget* parent = nullptr);

    // False when the session has no samples.csv.
    bool setSession(const QString& dir, bool lateral, QString* error);
    void setLateral(bool lateral) { lateral_ = lateral; }
    bool fit(QString* error);
    bool saveModel(QString* path, QString* error);
    bool hasModel() const { return has_model_; }
    const FopdtFitResult& result() const { return result_; }
    QString outputColumn() const;
    QString savedPath() const;

    QComboBox* inputBox() const { return input_box_; }
    QLabel* kLabel() const { return k_; }
    QLabel* tauLabel() const { return tau_; }
    QLabel* lLabel() const { return l_; }
    PlotView* responsePlot() const { return response_plot_; }

signals:
    void tuneRequested(const finlab::FopdtModel& model);

protected:
    void changeEvent(QEvent* e) override;
    // The plots decimate to their width: redraw them once the layout has sized them.
    void resizeEvent(QResizeEvent* e) override;

private:
    void retranslate();
    void showFit();

    QString dir_;
    bool lateral_ = false;
    bool has_model_ = false;
    QComboBox* input_box_;
    QLabel* input_label_;
    QLabel* k_name_;
    QLabel* tau_name_;
    QLabel* l_name_;
    QLabel* k_;
    QLabel* tau_;
    QLabel* l_;
    QLabel* details_;
    QPushButton* fit_button_;
    QPushButton* save_button_;
    QPushButton* tune_button_;
    PlotView* response_plot_;
    PlotView* input_plot_;
    StepRecord record_;
    std::size_t skipped_ = 0;
    FopdtFitResult result_;
    PlotHistory history_;
};

}  // namespace finlab::ui
