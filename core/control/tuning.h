#pragma once
// PID tuning rules on a FOPDT model (K > 0), all giving parallel-form gains in seconds.
//   simc   Skogestad's SIMC (tau_c = L by default); PID as the improved SIMC (Td = L/3, series
//          form converted to parallel).
//   imc    IMC / lambda tuning (Rivera, Morari & Skogestad 1986); lambda defaults to 1.7 L for
//          P and PI and 0.8 L for PID, the smallest values they recommend.
//   amigo  Åström & Hägglund's AMIGO (PI, PID).
//   zn     Ziegler–Nichols step response (reaction curve a = K L / tau).
//   zn-ultimate Ziegler–Nichols ultimate-sensitivity rule on Ku, Pu of the model.
//   cc     Cohen–Coon.
//   pm     the highest crossover frequency ωc that still meets a target phase margin (default
//          60°): the controller's shape is tied to ωc (PI: Ti = 1/ωc, the integral corner at the
//          crossover; PID: also Td = Ti/10), Kp makes |L(jωc)| = 1, and ωc is pushed up until the margin
//          computed on the exact loop reaches the target or the gain margin falls to its floor
//          (default 2, i.e. 6 dB: without it the PID family keeps PM 60° while GM tends to 1).
//          Like MATLAB's PID Tuner, it trades speed for a stated robustness; the shape rule is
//          this project's own.
#include <QString>
#include <QStringList>

#include "control/fopdt_plant.h"
#include "control/loop_analysis.h"
#include "control/pid_controller.h"

namespace finlab {

enum class ControllerType { P, PI, PID };
enum class TuningRule { Simc, Imc, Amigo, ZieglerNicholsStep, ZieglerNicholsUltimate, CohenCoon, PhaseMargin };

struct TuningOptions {
    double tau_c_s = -1.0;   // SIMC closed-loop time constant; < 0: L
    double lambda_s = -1.0;  // IMC; < 0: Rivera's smallest recommended value
    double phase_margin_deg = 60.0;
    double min_gain_margin = 2.0;  // pm design only
    double N = 10.0;         // derivative filter Tf = Td / N
};

struct TuningResult {
    PidGains gains;
    double Tf_s = 0.0;
    LoopFigures figures;
    UltimatePoint ultimate;
};

QStringList tuningRuleNames();
bool parseTuningRule(const QString& name, TuningRule* out);
QString tuningRuleName(TuningRule r);
bool parseControllerType(const QString& name, ControllerType* out);
QString controllerTypeName(ControllerType t);

// Empty when the gains a rule gave for `m` can be shown and run; otherwise the sentence naming
// the rule, the model and the gain (a nearly-zero K or L makes the rules divide by nearly zero).
QString tunedGainsProblem(const QString& rule_name, const FopdtPlant& m, const PidGains& gains);

// False with *error (one sentence) when the rule has no such controller type, the model or
// options cannot be used, or the gains come out unusable (tunedGainsProblem).
bool tune(const FopdtPlant& m, TuningRule rule, ControllerType type, const TuningOptions& options,
          TuningResult* out, QString* error);

}  // namespace finlab
