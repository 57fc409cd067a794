#pragma once
// The tuning panel's "Run on the rig": a reference (ForceReference spec, as `finlab track
// --reference`), a duration, b and f; the controller the panel shows is run through
// RigSession::startExperiment with core/control's runTracking, the job `finlab track` runs. A run
// that ends (completed or stopped) is handed on with every sample it recorded.
#include <QGroupBox>
#include <functional>
#include <memory>
#include <optional>

#include "control/feedforward.h"
#include "control/fopdt_plant.h"
#include "tuning/tracking_run_record.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

// The controller of a run, as the panel shows it at the moment Run is pressed.
struct RigRunController {
    QString name;        // "pi amigo", "paper-ff-pi", ...
    QString controller;  // "pi", "ff-pi", ...
    QString gains_source;  // as the saved run's files say it: "simc on the FOPDT", "paper", ...
    PidGains gains;
    double Tf_s = 0.0;
    std::shared_ptr<const Feedforward> feedforward;  // null: none
    std::optional<FopdtPlant> plant;                 // bounds the reference when no static model does
    std::optional<FopdtPlant> smith;                 // a Smith predictor on this model
};

// Fills the controller for a rig with these limits; false with *error when there is none to run.
using RigRunControllerSource = std::function<bool(const RigLimits& limits, RigRunController* out, QString* error)>;

class RigRunBox : public QGroupBox {
    Q_OBJECT
public:
    RigRunBox(RigSession* session, RigRunControllerSource controller, QWidget* parent = nullptr);

    bool runOnRig(const QString& reference, double duration_s, double b_deg, double f_hz, QString* error);
    bool isRunning() const { return pending_ != nullptr; }

signals:
    void runRecorded(const finlab::ui::TrackingRunRecord& run);
    void runFinished(bool completed, const QString& message);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void takeResult(bool ok, const QString& message);

    RigSession* session_;
    RigRunControllerSource controller_;
    std::shared_ptr<TrackingJobResult> pending_;
    TrackingRunRecord pending_record_;
    QLabel* reference_label_;
    QLabel* duration_label_;
    QLabel* b_label_;
    QLabel* f_label_;
    QLineEdit* reference_;
    QDoubleSpinBox* duration_;
    QDoubleSpinBox* b_;
    QDoubleSpinBox* f_;
    QPushButton* run_;
    QPushButton* stop_;
    QLabel* status_;
};

}  // namespace finlab::ui
