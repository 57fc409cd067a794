#pragma once
// The controllers `finlab track` offers, by name: [smith-][ff-](p|pi|pid), and the paper's
// presets (PAPER-TARGETS item 12; the paper states neither its PID form nor its sample time,
// so these are its numbers in this project's parallel form, seconds):
//   paper-p100, paper-p109, paper-p120   P, Kp 100 / 109 / 120 deg/N
//   paper-pi                             PI, Kp 80, Ki 0.12
//   paper-ff-p                           feedforward + P, Kp 10.9
//   paper-ff-pi                          feedforward + PI, Kp 9, Ki 0.05
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "control/loop_analysis.h"
#include "control/tuning.h"
#include "control/tracking_runner.h"

namespace finlab {

struct ControllerSpec {
    QString name;
    ControllerType type = ControllerType::PI;
    bool feedforward = false;
    bool smith = false;
    std::optional<PidGains> preset;  // the paper's gains for a paper-* name
};

QStringList controllerSpecNames();
bool parseControllerSpec(const QString& name, ControllerSpec* out, QString* error);
// The paper's gains for a plain p / pi / ff-p / ff-pi, used when neither gains nor a model are given.
std::optional<PidGains> paperGainsFor(const ControllerSpec& spec);
// Gains for a Smith predictor: IMC on the delay-free model, Kp = τ / (K λ), Ti = τ, λ default L.
PidGains smithGains(const FopdtPlant& m, ControllerType type, double lambda_s);

// JSON of numbers that may be infinite: JSON has no infinity, such a figure is written as null.
QJsonValue jsonNumber(double v);
QJsonObject gainsJson(const PidGains& g);
QJsonObject figuresJson(const LoopFigures& f);
QJsonObject metricsJson(const TrackingMetrics& m);

}  // namespace finlab
