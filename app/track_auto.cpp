// finlab track --auto: the whole chain on the simulated rig, each part by the project's own code:
// a modulated amplitude sweep (experiments) -> static model (identification), an amplitude step
// test -> FOPDT (identification), tuning (control), then tracking with each built-in candidate and
// with the paper's FF-PI gains on the same reference, run length and seed.
#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <cmath>

#include "command_line.h"
#include "experiments/profile_runner.h"
#include "identification/fopdt_fit.h"
#include "identification/static_fit.h"
#include "io/json_file.h"
#include "rig/acquisition.h"
#include "rig/pipeline.h"
#include "track_session.h"

namespace finlab::cli {

namespace {
// The commanded a, b and the cycle-averaged forward force of every sample with a whole cycle.
class CycleMeanCollector final : public SampleConsumer {
public:
    void consume(const ProcessedSample& s) override
    {
        if (!started_) {
            started_ = true;
            t0_ = s.raw.t_s;
        }
        if (std::isnan(s.forward_cycle_N))
            return;
        t.push_back(s.raw.t_s - t0_);
        a.push_back(s.raw.waveform.a_deg);
        b.push_back(s.raw.waveform.b_deg);
        y.push_back(s.forward_cycle_N);
    }
    std::vector<double> t, a, b, y;

private:
    bool started_ = false;
    double t0_ = 0.0;
};

// Runs a profile on a fresh rig (tared) and collects its cycle means.
bool collect(const RigOptions& options, const ProfileRunner::Profile& profile, double duration, double tare_s,
             CycleMeanCollector* out, QString* error)
{
    std::unique_ptr<Rig> rig = options.makeRig(error);
    if (!rig || !rig->open(error))
        return false;
    AcquisitionPipeline pipeline(options.mapping);
    AcquisitionLoop loop(*rig, pipeline);
    bool ok = tare_s <= 0.0 || loop.tare(tare_s, error);
    if (ok) {
        ProfileRunner runner(*rig, profile, duration);
        loop.addConsumer(out);
        ok = runner.run(loop, error, &stopRequested());
    }
    rig->close();
    return ok;
}
}  // namespace

int runTrackAuto(const TrackRequest& base, const QString& dir)
{
    const QString cmd = "track";
    QString message;
    const QString auto_dir = QDir(dir).filePath("auto");
    if (!QDir().mkpath(auto_dir))
        return fail(cmd, QStringLiteral("%1: cannot create the folder").arg(auto_dir), kRuntimeFailure);
    installStopSignals();

    // 1. Static model from the paper's amplitude-modulated sweep at 1.4 Hz, b = 0 (item 7).
    const ModulationProfile modulation = ModulationProfile::amplitude();
    CycleMeanCollector sweep;
    if (!collect(base.rig, [&](double t) { return modulation.at(t); }, modulation.duration_s, base.tare_s, &sweep, &message))
        return fail(cmd, "modulated sweep: " + message, kRuntimeFailure);
    StaticFitData data{InputSeries::fromSamples(sweep.t, sweep.a, sweep.b), sweep.y};
    StaticFitOptions fit_options;
    fit_options.target = "forward_cycle_N";
    if (!parseBasket("a,a2,a3", &fit_options.terms, &message))
        return fail(cmd, message, kRuntimeFailure);
    StaticFitResult static_fit;
    if (!fitStaticModel(data, fit_options, &static_fit, &message))
        return fail(cmd, "static fit: " + message, kRuntimeFailure);
    const QString static_path = QDir(auto_dir).filePath("static.json");
    if (!saveJsonFile(static_path, static_fit.toJson(), &message))
        return fail(cmd, message, kRuntimeFailure);

    // 2. FOPDT from amplitude steps 25 -> 50 deg around the tracking range (item 10's test, moved
    //    to where the loop will work: the onset below 20 deg is the feedforward's business).
    StepProfile steps;
    steps.from = 25.0;
    steps.to = 50.0;
    steps.operating_point = {25.0, base.config.b_deg, base.config.f_hz};
    steps.pre_s = 6.0;
    steps.post_s = 8.0;
    steps.repeats = 2;
    if (const QString why = steps.check(base.config.limits); !why.isEmpty())
        return fail(cmd, "step test: " + why, kBadInput);
    CycleMeanCollector step_data;
    if (!collect(base.rig, [&](double t) { return steps.at(t); }, steps.durationS(), base.tare_s, &step_data, &message))
        return fail(cmd, "step test: " + message, kRuntimeFailure);
    StepRecord record{"step test", step_data.t, step_data.a, step_data.y};
    FopdtFitResult fopdt_fit;
    if (!fitFopdt({record}, {}, &fopdt_fit, &message))
        return fail(cmd, "FOPDT fit: " + message, kRuntimeFailure);
    QJsonObject fopdt_json = fopdt_fit.model.toJson();
    const QString fopdt_path = QDir(auto_dir).filePath("fopdt.json");
    if (!saveJsonFile(fopdt_path, fopdt_json, &message))
        return fail(cmd, message, kRuntimeFailure);
    const FopdtPlant plant{fopdt_fit.model.K, fopdt_fit.model.tau_s, fopdt_fit.model.L_s, fopdt_fit.model.fit_percent};
    out() << "identified: static " << termNames(static_fit.model.terms).join(", ") << " (MAE "
          << QString::number(static_fit.mae_percent, 'f', 2) << " %), FOPDT K " << plant.K << " N/deg, tau "
          << plant.tau_s << " s, L " << plant.L_s << " s (fit " << QString::number(plant.fit_percent, 'f', 1) << " %)"
          << Qt::endl;

    auto feedforward = std::make_shared<StaticModelFeedforward>(static_fit.model, base.config.limits, static_path);

    // The paper's own feedforward: the basket it kept, {a, b} (PAPER-TARGETS item 9), fitted on
    // the same sweep (b is held at 0 there, so the fit reports it dependent and keeps a).
    StaticFitOptions paper_options = fit_options;
    if (!parseBasket("a,b", &paper_options.terms, &message))
        return fail(cmd, message, kRuntimeFailure);
    StaticFitResult paper_fit;
    if (!fitStaticModel(data, paper_options, &paper_fit, &message))
        return fail(cmd, "static fit {a, b}: " + message, kRuntimeFailure);
    const QString paper_static_path = QDir(auto_dir).filePath("static_paper_basket.json");
    if (!saveJsonFile(paper_static_path, paper_fit.toJson(), &message))
        return fail(cmd, message, kRuntimeFailure);
    auto paper_feedforward = std::make_shared<StaticModelFeedforward>(paper_fit.model, base.config.limits, paper_static_path);

    // 3. Candidates: feedforward that looks ahead by L and inverts tau, feedback tuned by each rule.
    struct Candidate {
        QString controller;
        TuningRule rule;
    };
    const QList<Candidate> candidates = {{"ff-pi", TuningRule::Amigo}, {"ff-pi", TuningRule::Imc},
                                         {"ff-pi", TuningRule::Simc},  {"ff-pi", TuningRule::PhaseMargin},
                                         {"smith-ff-pi", TuningRule::Simc}};
    QJsonArray tried;
    int best = -1;
    double best_rmse = INFINITY;
    TrackRequest best_req;
    for (int i = 0; i < candidates.size(); ++i) {
        TrackRequest req = base;
        if (!parseControllerSpec(candidates[i].controller, &req.controller, &message))
            return fail(cmd, message, kRuntimeFailure);
        req.config.feedforward = feedforward;
        req.fopdt = plant;
        req.rule = candidates[i].rule;
        req.gains.reset();
        req.config.preview_s = plant.L_s;
        req.config.ff_lag_s = plant.tau_s;
        if (!prepareTrack(&req, &message))
            return fail(cmd, message, kBadInput);
        const QString name = req.controller.name + "-" + (req.controller.smith ? QStringLiteral("imc") : tuningRuleName(req.rule));
        TrackOutcome outcome;
        const int code = runTrackSession(req, QDir(dir).filePath("candidates/" + name), &outcome, true);
        if (code != kOk)
            return code;
        tried.append(QJsonObject{{"name", name}, {"gains", gainsJson(req.config.pid.gains)},
                                 {"rmse_N", jsonNumber(outcome.metrics.rmse_N)}});
        out() << "  candidate " << name << ": rmse " << QString::number(outcome.metrics.rmse_N, 'f', 4) << " N" << Qt::endl;
        if (outcome.metrics.rmse_N < best_rmse) {
            best_rmse = outcome.metrics.rmse_N;
            best = i;
            best_req = req;
            best_req.gains_source = name;
        }
    }
    TrackOutcome auto_outcome;
    if (const int code = runTrackSession(best_req, auto_dir, &auto_outcome, true); code != kOk)
        return code;

    // 4. The paper's FF-PI: its gains and its feedforward (the inverse of its {a, b} least-squares
    //    model), on the same reference, run length and seed. Also run on the app's cubic model,
    //    so the share of the gain that comes from the better static model is on record.
    TrackRequest paper = base;
    parseControllerSpec("paper-ff-pi", &paper.controller, &message);
    paper.config.feedforward = paper_feedforward;
    paper.gains.reset();
    if (!prepareTrack(&paper, &message))
        return fail(cmd, message, kBadInput);
    TrackOutcome paper_outcome;
    if (const int code = runTrackSession(paper, QDir(dir).filePath("paper_ff_pi"), &paper_outcome, true); code != kOk)
        return code;
    TrackRequest paper_cubic = paper;
    paper_cubic.config.feedforward = feedforward;
    TrackOutcome paper_cubic_outcome;
    if (const int code = runTrackSession(paper_cubic, QDir(dir).filePath("candidates/paper-ff-pi-cubic-model"),
                                         &paper_cubic_outcome, true);
        code != kOk)
        return code;

    const PidGains& g = best_req.config.pid.gains;
    const double ratio = auto_outcome.metrics.rmse_N / paper_outcome.metrics.rmse_N;
    const QJsonObject comparison{
        {"reference", base.config.reference.spec()},
        {"duration_s", base.config.duration_s},
        {"seed", QString::number(base.rig.seed)},
        {"static_model", static_path},
        {"fopdt", fopdt_json},
        {"auto", QJsonObject{{"controller", best_req.controller.name}, {"tuning", best_req.gains_source},
                             {"gains", gainsJson(g)}, {"preview_s", best_req.config.preview_s},
                             {"ff_lag_s", best_req.config.ff_lag_s}, {"rmse_N", jsonNumber(auto_outcome.metrics.rmse_N)},
                             {"max_abs_error_N", jsonNumber(auto_outcome.metrics.max_abs_error_N)}}},
        {"paper_ff_pi", QJsonObject{{"gains", gainsJson(paper.config.pid.gains)},
                                    {"static_model", paper_static_path},
                                    {"rmse_N", jsonNumber(paper_outcome.metrics.rmse_N)},
                                    {"max_abs_error_N", jsonNumber(paper_outcome.metrics.max_abs_error_N)}}},
        {"paper_ff_pi_on_cubic_model", QJsonObject{{"rmse_N", jsonNumber(paper_cubic_outcome.metrics.rmse_N)}}},
        {"rmse_ratio", jsonNumber(ratio)},
        {"candidates", tried}};
    if (!saveJsonFile(QDir(dir).filePath("comparison.json"), comparison, &message))
        return fail(cmd, message, kRuntimeFailure);
    out() << "auto: " << best_req.gains_source << " (Kp " << g.Kp << ", Ki " << g.Ki << ", Kd " << g.Kd
          << ", preview " << best_req.config.preview_s << " s, lag " << best_req.config.ff_lag_s << " s): rmse "
          << QString::number(auto_outcome.metrics.rmse_N, 'f', 4) << " N" << Qt::endl;
    out() << "paper ff-pi (Kp 9, Ki 0.05, feedforward of its {a, b} model): rmse "
          << QString::number(paper_outcome.metrics.rmse_N, 'f', 4) << " N (on the cubic model: "
          << QString::number(paper_cubic_outcome.metrics.rmse_N, 'f', 4) << " N)" << Qt::endl;
    out() << "ratio " << QString::number(ratio, 'f', 3) << "; wrote " << QDir(dir).filePath("comparison.json") << Qt::endl;
    (void)best;
    return kOk;
}

}  // namespace finlab::cli
