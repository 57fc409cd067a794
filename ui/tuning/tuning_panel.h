#pragma once
// Analysis > Controller tuning…: a P/PI/PID (optionally with the static model's feedforward, and
// with a Smith predictor on the model) for a FOPDT model, tuned by one of `finlab tune`'s rules,
// set to the paper's gains, or edited by hand; the loop's margins and Ms and the simulated step
// and half-sine responses on the model follow every change (core/control, as `finlab tune`
// computes them, `finlab tune --smith` with the predictor). "Run on rig" tracks a
// reference on the connected rig through RigSession::startExperiment, as `finlab track` does;
// every run is kept for comparison and saved in the sessions folder (RunComparison).
#include <QWidget>
#include <memory>
#include <optional>

#include "control/feedforward.h"
#include "control/fopdt_plant.h"
#include "control/loop_analysis.h"
#include "control/tuning_responses.h"
#include "identification/fopdt_model.h"
#include "plot/plot_history.h"
#include "rig/rig_limits.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class PlotView;
class RigRunBox;
class RunComparison;
struct RigRunController;

class TuningPanel : public QWidget {
    Q_OBJECT
public:
    // Figures shown live, by name for the tests: "pm", "gm", "ms", "wc", "ku", "pu", "overshoot",
    // "rise", "settling", "hs_rmse".
    explicit TuningPanel(RigSession* session, QWidget* parent = nullptr);

    void setModel(const FopdtModel& model);
    // A fit-step JSON, read as `finlab tune --model` reads it.
    bool loadModel(const QString& path, QString* error);
    // A `finlab fit` JSON for the feedforward of the ff controllers on the rig.
    bool loadStaticModel(const QString& path, QString* error);
    bool hasModel() const { return has_model_; }

    // "simc", "amigo", ... (tuningRuleNames()), "smith-imc", "paper-p100", ..., or "manual".
    bool setRule(const QString& name);
    QString rule() const;
    // "p", "pi" or "pid".
    void setControllerType(const QString& type);
    QString controllerType() const;
    // What the rule box shows for a rule's command-line name, and the command it stands for.
    static QString ruleTitle(const QString& rule);
    static QString ruleCommand(const QString& rule);
    void setFeedforward(bool on);
    // A Smith predictor on the model: in the margins, the simulated responses and the run on the rig.
    void setSmithPredictor(bool on);
    bool smithPredictor() const;
    void setGains(const PidGains& g);
    const PidGains& gains() const { return gains_; }
    double filterTime() const { return Tf_s_; }
    const LoopFigures& figures() const { return figures_; }
    const UltimatePoint& ultimate() const { return ultimate_; }
    const TuningResponses& responses() const { return responses_; }
    QString figureText(const QString& name) const;
    QString statusText() const;

    // Starts a tracking run on the connected rig with the controller as shown.
    bool runOnRig(const QString& reference, double duration_s, double b_deg, double f_hz, QString* error);
    bool isRunning() const;
    RunComparison* comparison() const { return comparison_; }
    QDoubleSpinBox* kpBox() const { return kp_; }
    QDoubleSpinBox* kiBox() const { return ki_; }
    PlotView* stepPlot() const { return step_plot_; }
    PlotView* halfSinePlot() const { return half_sine_plot_; }

signals:
    void runFinished(bool completed, const QString& message);

protected:
    void changeEvent(QEvent* e) override;

private:
    void buildControls();
    void retranslate();
    void applyRule();
    void gainsEdited();
    void updateAnalysis();
    // No analysis to show (no model, gains refused): `why` in the status line, figures and
    // simulated responses emptied.
    void clearAnalysis(const QString& why);
    void showResponses(const QString& step_title, const QString& half_sine_title);
    void showGains();
    void chooseModelFile();
    void chooseStaticFile();
    bool currentController(const RigLimits& limits, RigRunController* out, QString* error) const;
    QString controllerName() const;

    RigSession* session_;
    bool has_model_ = false;
    FopdtPlant plant_;
    QString model_source_;
    std::shared_ptr<StaticModelFeedforward> static_ff_;
    QString static_source_;
    PidGains gains_;
    double Tf_s_ = 0.0;
    bool analysis_valid_ = false;
    LoopFigures figures_;
    UltimatePoint ultimate_;
    TuningResponses responses_;
    PlotHistory step_history_, half_sine_history_;

    QGroupBox* model_group_;
    QGroupBox* controller_group_;
    QGroupBox* figures_group_;
    QLabel* model_label_;
    QPushButton* load_model_;
    QLabel* type_label_;
    QLabel* rule_label_;
    QComboBox* type_box_;
    QComboBox* rule_box_;
    QCheckBox* feedforward_;
    QCheckBox* smith_;
    QPushButton* load_static_;
    QLabel* static_label_;
    QLabel* gain_labels_[4];
    QDoubleSpinBox* kp_;
    QDoubleSpinBox* ki_;
    QDoubleSpinBox* kd_;
    QDoubleSpinBox* tf_;
    QLabel* figure_names_[10];
    QLabel* figure_values_[10];
    QLabel* status_;
    RigRunBox* run_box_;
    PlotView* step_plot_;
    PlotView* half_sine_plot_;
    RunComparison* comparison_;
};

}  // namespace finlab::ui
