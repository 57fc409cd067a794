// finlab tune: PID gains from a FOPDT model (fit-step's JSON), with the loop's robustness figures
// and its closed-loop step and half-sine responses simulated on the model.
#include <QJsonArray>
#include <QJsonObject>
#include <cmath>

#include "command_line.h"
#include "commands.h"
#include "control/controller_spec.h"
#include "control/tuning.h"
#include "control/tuning_responses.h"
#include "io/csv_writer.h"
#include "io/json_file.h"

namespace finlab::cli {

namespace {
constexpr double kMaxResponseSeconds = 3600.0;

QString num(double v, int precision = 4)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("inf");
}

QJsonObject responseJson(const ResponseMetrics& m, bool step, double saturated_s)
{
    QJsonObject o{{"rmse_N", jsonNumber(m.rmse)}, {"iae_Ns", jsonNumber(m.iae)},
                  {"max_abs_error_N", jsonNumber(m.max_abs_error)}, {"saturated_s", saturated_s}};
    if (step) {
        o.insert("overshoot_percent", jsonNumber(m.overshoot_percent));
        o.insert("rise_time_s", jsonNumber(m.rise_time_s));
        o.insert("settling_time_s", jsonNumber(m.settling_time_s));
    }
    return o;
}
}  // namespace

int runTune(const QStringList& args)
{
    const QString cmd = "tune";
    QCommandLineParser p;
    p.addOption({"model", "FOPDT model: the JSON of finlab fit-step.", "FOPDT.json"});
    p.addOption({"rule", "Tuning rule: " + tuningRuleNames().join(", ") + " (default simc).", "RULE", "simc"});
    p.addOption({"type", "Controller: p, pi (default) or pid.", "TYPE", "pi"});
    p.addOption({"pm", "pm rule: target phase margin in deg (default 60).", "DEG"});
    p.addOption({"gm", "pm rule: smallest gain margin allowed (default 2).", "X"});
    p.addOption({"lambda", "imc rule: closed-loop time constant in s (default 1.7 L, 0.8 L for pid).", "S"});
    p.addOption({"tau-c", "simc rule: closed-loop time constant in s (default L).", "S"});
    p.addOption({"N", "Derivative filter: Tf = Td / N (default 10).", "N"});
    p.addOption({"a-max", "Largest amplitude of the simulated responses, deg (default 60: the limit at b = 0, 1.4 Hz).", "DEG"});
    p.addOption({"duration", "Length of each simulated response in s (default 20).", "S"});
    p.addOption({"smith", "Smith predictor on the model (finlab track's smith-* controllers): the figures and responses are\n"
                          "those of the loop with the predictor. Without --rule the gains are IMC on the delay-free model\n"
                          "(rule smith-imc: Kp = tau / (K lambda), Ti = tau; lambda from --lambda, default L)."});
    p.addOption({"json", "Write the gains, figures and responses to this JSON file.", "OUT.json"});
    p.addOption({"responses", "Also write the simulated responses to this CSV.", "FILE.csv"});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Tune a P/PI/PID (parallel form, seconds: u = Kp e + Ki integral(e) dt + Kd de/dt) on a FOPDT\n"
                     "model K e^(-L s) / (tau s + 1), and report phase margin, gain margin, Ms and crossover on the\n"
                     "exact loop, the model's ultimate gain and period, and closed-loop step and half-sine responses.\n"
                     "With --smith, a Smith predictor on the model compensates its dead time.",
                     &code))
        return code;
    if (!p.isSet("model"))
        return fail(cmd, "--model: give the FOPDT JSON of finlab fit-step", kBadInput);
    const bool smith = p.isSet("smith");
    const bool smith_imc = smith && !p.isSet("rule");  // --smith alone: its own gains
    TuningRule rule;
    if (!parseTuningRule(p.value("rule"), &rule))
        return fail(cmd, QStringLiteral("--rule: unknown rule '%1' (one of: %2)").arg(p.value("rule"), tuningRuleNames().join(", ")), kBadInput);
    ControllerType type;
    if (!parseControllerType(p.value("type"), &type))
        return fail(cmd, QStringLiteral("--type: '%1' is not p, pi or pid").arg(p.value("type")), kBadInput);
    TuningOptions o;
    double a_max = 60.0, duration = 20.0;
    QString message;
    if (!numberOption(p, "pm", &o.phase_margin_deg, &message) || !numberOption(p, "gm", &o.min_gain_margin, &message)
        || !numberOption(p, "lambda", &o.lambda_s, &message) || !numberOption(p, "tau-c", &o.tau_c_s, &message)
        || !numberOption(p, "N", &o.N, &message) || !numberOption(p, "a-max", &a_max, &message)
        || !numberOption(p, "duration", &duration, &message))
        return fail(cmd, message, kBadInput);
    if (p.isSet("pm") && !(o.phase_margin_deg > 0.0 && o.phase_margin_deg < 90.0))
        return fail(cmd, "--pm: give a phase margin between 0 and 90 deg", kBadInput);
    if (p.isSet("gm") && o.min_gain_margin < 1.0)
        return fail(cmd, "--gm: a gain margin below 1 is an unstable loop", kBadInput);
    if (p.isSet("lambda") && o.lambda_s <= 0.0)
        return fail(cmd, "--lambda: must be greater than 0 s", kBadInput);
    if (p.isSet("tau-c") && o.tau_c_s < 0.0)
        return fail(cmd, "--tau-c: must not be negative", kBadInput);
    if (o.N <= 0.0)
        return fail(cmd, "--N: must be greater than 0", kBadInput);
    if (a_max <= 0.0 || duration <= 0.0)
        return fail(cmd, "--a-max and --duration must be greater than 0", kBadInput);
    // Each response is simulated at 1 ms and kept whole for the JSON and the CSV.
    if (duration > kMaxResponseSeconds)
        return fail(cmd, QStringLiteral("--duration: %1 s is longer than the %2 s a simulated response may last")
                             .arg(duration).arg(kMaxResponseSeconds), kBadInput);
    if (const QString clash = sameFileClash({{"--model", p.value("model")}, {"--json", p.value("json")},
                                             {"--responses", p.value("responses")}});
        !clash.isEmpty())
        return fail(cmd, clash, kBadInput);

    FopdtPlant model;
    if (!FopdtPlant::readJson(p.value("model"), &model, &message))
        return fail(cmd, message, kBadInput);
    TuningResult r;
    if (smith_imc) {
        r.gains = smithGains(model, type, o.lambda_s);
        r.ultimate = ultimatePoint(model);
        if (const QString bad = tunedGainsProblem(QStringLiteral("smith-imc"), model, r.gains); !bad.isEmpty())
            return fail(cmd, QStringLiteral("%1 (model %2)").arg(bad, p.value("model")), kBadInput);
    } else if (!tune(model, rule, type, o, &r, &message)) {
        return fail(cmd, QStringLiteral("%1 (model %2)").arg(message, p.value("model")), kBadInput);
    }
    if (smith)  // the margins of the loop the predictor closes
        r.figures = analyseLoop(model, r.gains, r.Tf_s, 20000, model);
    const QString rule_name = smith_imc ? QStringLiteral("smith-imc") : tuningRuleName(rule);

    // Responses on the model from rest, amplitude bounded to [0, a_max], anti-windup on.
    PidSettings settings;
    settings.gains = r.gains;
    settings.Tf_s = r.Tf_s;
    const TuningResponses responses = simulateTuningResponses(model, settings, a_max, duration, false, smith);
    const SimulatedResponse& step = responses.step;
    const SimulatedResponse& half_sine = responses.half_sine;
    const ResponseMetrics& sm = responses.step_metrics;
    const ResponseMetrics& hm = responses.half_sine_metrics;
    const double step_to = responses.step_to_N;
    const double hs_min = responses.half_sine_min_N, hs_max = responses.half_sine_max_N;
    const double hs_period = responses.half_sine_period_s;

    const QString form = "parallel: u = Kp e + Ki integral(e) dt + Kd s/(Tf s + 1) e, seconds, e in N, u in deg";
    QJsonObject json{{"rule", rule_name},
                     {"type", controllerTypeName(type)},
                     {"smith", smith},
                     {"form", form},
                     {"model", QJsonObject{{"kind", "fopdt"}, {"K", model.K}, {"tau_s", model.tau_s}, {"L_s", model.L_s},
                                           {"file", p.value("model")}}},
                     {"Kp", r.gains.Kp},
                     {"Ki", r.gains.Ki},
                     {"Kd", r.gains.Kd},
                     {"Ti_s", r.gains.Ti()},
                     {"Td_s", r.gains.Td()},
                     {"Tf_s", r.Tf_s},
                     {"ultimate_gain", jsonNumber(r.ultimate.Ku)},
                     {"ultimate_period_s", jsonNumber(r.ultimate.Pu_s)}};
    const QJsonObject fig = figuresJson(r.figures);
    for (auto it = fig.begin(); it != fig.end(); ++it)
        json.insert(it.key(), it.value());
    QJsonObject step_json = responseJson(sm, true, step.saturated_s);
    step_json.insert("reference", QStringLiteral("step:from=0,to=%1,at=1").arg(step_to));
    QJsonObject hs_json = responseJson(hm, false, half_sine.saturated_s);
    hs_json.insert("reference", QStringLiteral("half-sine:min=%1,max=%2,period=%3").arg(hs_min).arg(hs_max).arg(hs_period));
    json.insert("step_response", step_json);
    json.insert("half_sine_response", hs_json);
    json.insert("simulation", QJsonObject{{"dt_s", 1e-3}, {"duration_s", duration}, {"a_max_deg", a_max},
                                          {"dead_time", "exact (transport delay, linear interpolation)"}});

    if (p.isSet("json") && !saveJsonFile(p.value("json"), json, &message))
        return fail(cmd, message, kRuntimeFailure);
    if (p.isSet("responses")) {
        CsvWriter csv;
        if (!csv.open(p.value("responses"), &message))
            return fail(cmd, message, kRuntimeFailure);
        csv.writeMeta("model", QStringLiteral("K %1 N/deg, tau %2 s, L %3 s").arg(model.K).arg(model.tau_s).arg(model.L_s));
        csv.writeMeta("controller", QStringLiteral("%1 %2: Kp %3, Ki %4, Kd %5, Tf %6 s")
                                        .arg(rule_name, controllerTypeName(type)).arg(r.gains.Kp).arg(r.gains.Ki)
                                        .arg(r.gains.Kd).arg(r.Tf_s));
        csv.writeMeta("form", form);
        csv.writeHeader({"t_s", "step_reference_N", "step_force_N", "step_a_deg", "half_sine_reference_N",
                         "half_sine_force_N", "half_sine_a_deg"});
        for (std::size_t i = 0; i < step.t_s.size(); i += 10)  // every 10 ms
            csv.writeRow({step.t_s[i], step.reference[i], step.output[i], step.command[i], half_sine.reference[i],
                          half_sine.output[i], half_sine.command[i]});
        if (!csv.close(&message))
            return fail(cmd, message, kRuntimeFailure);
    }

    out() << rule_name << " " << controllerTypeName(type) << " on K " << num(model.K) << " N/deg, tau "
          << num(model.tau_s) << " s, L " << num(model.L_s) << " s (parallel form, seconds"
          << (smith ? "; Smith predictor on the model" : "") << ")" << Qt::endl;
    out() << "Kp " << num(r.gains.Kp) << " deg/N, Ki " << num(r.gains.Ki) << " deg/(N s), Kd " << num(r.gains.Kd)
          << " deg s/N (Ti " << num(r.gains.Ti()) << " s, Td " << num(r.gains.Td()) << " s, Tf " << num(r.Tf_s) << " s)"
          << Qt::endl;
    out() << "phase margin " << num(r.figures.phase_margin_deg) << " deg, gain margin " << num(r.figures.gain_margin)
          << ", Ms " << num(r.figures.Ms) << ", crossover " << num(r.figures.crossover_rad_s) << " rad/s"
          << (r.figures.stable ? "" : " (UNSTABLE)") << Qt::endl;
    out() << "ultimate gain " << num(r.ultimate.Ku) << " deg/N, ultimate period " << num(r.ultimate.Pu_s) << " s" << Qt::endl;
    out() << "step to " << num(step_to) << " N: overshoot " << num(sm.overshoot_percent, 3) << " %, rise "
          << num(sm.rise_time_s, 3) << " s, settling " << num(sm.settling_time_s, 3) << " s; half-sine rmse "
          << num(hm.rmse, 3) << " N" << Qt::endl;
    return kOk;
}

}  // namespace finlab::cli
