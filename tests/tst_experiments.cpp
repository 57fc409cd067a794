// Sweeps, the adaptive design, sessions and the modulation/step profiles, run in process on the
// simulated rig in virtual time.
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "experiments/adaptive_design.h"
#include "experiments/profile_job.h"
#include "experiments/profile_runner.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_runner.h"
#include "experiments/sweep_session.h"
#include "experiments/test_design.h"
#include "rig/pipeline.h"
#include "rig/sim/sim_rig.h"

using namespace finlab;

namespace {

SweepPlan preset(const QString& name)
{
    SweepPlan plan;
    QString error;
    if (!SweepPlan::preset(name, RigLimits{}, &plan, &error))
        qFatal("%s", qPrintable(error));
    return plan;
}

SweepPlan smallPlan()
{
    SweepPlan plan;
    plan.name = "small";
    plan.a = {20, 60, 10};
    plan.b = {-20, 20, 10};
    plan.f = {1.0, 1.8, 0.2};
    return plan;
}

// One rig + pipeline + loop, tared, as the CLI builds them.
struct Bench {
    explicit Bench(quint64 seed) : rig([&] { SimRigConfig c; c.seed = seed; return c; }()), loop(rig, pipeline)
    {
        QString e;
        rig.open(&e);
        loop.tare(2.0, &e);
    }
    SimRig rig;
    AcquisitionPipeline pipeline;
    AcquisitionLoop loop;
};

std::vector<TestResult> runPlan(const SweepPlan& plan, quint64 seed, std::vector<TestResult> done = {},
                                std::size_t stop_after = 0)
{
    Bench bench(seed);
    const auto design = makeDesign(plan);
    SweepRunner runner(bench.rig, plan, *design, std::move(done));
    runner.setCallbacks({[&](const TestResult&, QString*) {
                             if (stop_after && runner.results().size() >= stop_after)
                                 runner.abort();
                             return true;
                         },
                         {},
                         {}});
    QString error;
    if (!runner.run(bench.loop, &error))
        qFatal("sweep failed: %s", qPrintable(error));
    return runner.results();
}

bool sameRegime(const TailWaveform& x, const TailWaveform& y)
{
    return std::abs(x.a_deg - y.a_deg) < 1e-9 && std::abs(x.b_deg - y.b_deg) < 1e-9 && std::abs(x.f_hz - y.f_hz) < 1e-9;
}

QString planError(const QByteArray& json)
{
    SweepPlan plan;
    QString error;
    if (SweepPlan::fromJson(QJsonDocument::fromJson(json).object(), RigLimits{}, &plan, &error))
        return {};
    return error;
}

}  // namespace

class TestExperiments : public QObject {
    Q_OBJECT
private slots:
    void paperPresetIsThePapersGrid()
    {
        const SweepPlan plan = preset("paper");
        const std::vector<TailWaveform> points = plan.gridPoints();
        qInfo("paper grid: %zu tests, estimated tank time %.2f h", points.size(),
              estimatedTimeLeftS(plan, GridDesign(plan).outlook({})) / 3600.0);
        QVERIFY(points.size() >= 2100 && points.size() <= 2300);
        double flapping = 0;
        for (const TailWaveform& w : points) {
            QVERIFY2(plan.limits.allows(w), qPrintable(plan.limits.check(w)));
            flapping += plan.cycles_per_test / w.f_hz;
        }
        QVERIFY(flapping > 1.8 * 3600 && flapping < 2.5 * 3600);  // "about two hours of flapping"
        // Serpentine: consecutive tests never jump by more than one step in a or b.
        for (std::size_t i = 1; i < points.size(); ++i) {
            QVERIFY(std::abs(points[i].a_deg - points[i - 1].a_deg) <= 5.0 + 1e-9);
            QVERIFY(std::abs(points[i].b_deg - points[i - 1].b_deg) <= 5.0 + 1e-9);
        }
        // The best regime of the paper is on the grid, at the servo speed limit.
        QVERIFY(std::any_of(points.begin(), points.end(), [](const TailWaveform& w) { return sameRegime(w, {60, 0, 1.4}); }));
    }

    void planJsonRoundTrips()
    {
        QTemporaryDir dir;
        SweepPlan plan = preset("adaptive");
        plan.cycles_per_test = 7;
        plan.limits.speed_limit_deg_hz = 80;
        QString error;
        QVERIFY2(plan.save(dir.filePath("p.json"), &error), qPrintable(error));
        SweepPlan back;
        QVERIFY2(SweepPlan::load(dir.filePath("p.json"), RigLimits{}, &back, &error), qPrintable(error));
        QCOMPARE(back.toJson(), plan.toJson());
        QCOMPARE(back.cycles_per_test, 7);
        QCOMPARE(back.strategy, SweepPlan::Strategy::Adaptive);
    }

    void badPlansNameTheField()
    {
        const QByteArray ok = R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                                  "f_Hz": {"from": 1, "to": 2, "step": 0.2}})";
        QCOMPARE(planError(ok), QString());
        struct Case { QByteArray json; QString says; };
        const QList<Case> cases = {
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}, "cycles": 5})", "cycles: unknown key"},
            {R"({"a_deg": {"from": 10, "to": 60, "stride": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "a_deg.stride: unknown key"},
            {R"({"a_deg": {"from": 40, "to": 30, "step": 5}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "a_deg: empty range"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 0}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "a_deg.step: must be greater than 0"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -30, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "b_deg.from: -30 is outside the limit |b| <= 20 deg"},
            {R"({"a_deg": {"from": 10, "to": 70, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "a_deg.to: 70 is outside the limit a <= 60 deg"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 0, "to": 2, "step": 0.2}})", "f_Hz.from: 0 is outside the limit f > 0 Hz"},
            {R"({"a_deg": {"from": 50, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 10, "to": 12, "step": 1}})", "no grid point satisfies"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}, "limits": {"b_max_deg": 30}})", "limits.b_max_deg"},
            {R"({"a_deg": {"from": "ten", "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "a_deg.from: must be a number"},
            {R"({"b_deg": {"from": -20, "to": 20, "step": 10}, "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "a_deg: missing"},
            {R"({"strategy": "random", "a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "strategy"},
        };
        for (const Case& c : cases) {
            const QString e = planError(c.json);
            QVERIFY2(e.startsWith(c.says) || e.contains(c.says), qPrintable(c.says + " -> " + e));
        }
    }

    void controllableRuleOnKnownData()
    {
        // At 1.4 Hz: an onset to 15 deg, then linear; side force -0.01 N per deg of b. At 1.0 Hz
        // the force is negative everywhere. No noise: sd 0.
        std::vector<TestResult> results;
        auto add = [&](double a, double b, double f, double forward, double lateral) {
            TestResult r;
            r.index = results.size();
            r.waveform = {a, b, f};
            r.forward_N = forward;
            r.lateral_N = lateral;
            r.samples = 357;
            results.push_back(r);
        };
        for (double a = 5; a <= 60; a += 5) {
            add(a, 0, 1.4, a < 15 ? -0.01 : a == 15 ? 0.05 : 0.01 * a - 0.05, 0.0);
            add(a, 0, 1.0, -0.002 * a, 0.0);
        }
        for (double b : {-20.0, -10.0, 10.0, 20.0})
            for (double a : {20.0, 30.0, 40.0})
                add(a, b, 1.4, 0.01 * a - 0.05, -0.01 * b);
        SweepSummary s = analyseSweep(results);
        QVERIFY(s.controllable);
        QCOMPARE(s.controllable->f_hz, 1.4);
        QCOMPARE(s.controllable->a_min_deg, 20.0);  // 0.05 N at 15 deg is below 15 % of 0.55 N
        QCOMPARE(s.controllable->a_max_deg, 60.0);
        QVERIFY(std::abs(s.controllable->slope_N_per_deg - 0.01) < 1e-12);
        QVERIFY(s.controllable->side_follows_b.value_or(false));
        QCOMPARE(s.band_f_min_hz, 1.4);
        QCOMPARE(s.band_f_max_hz, 1.4);
        QCOMPARE(s.best.waveform.a_deg, 60.0);
        QVERIFY(std::abs(s.negative_share - 14.0 / results.size()) < 1e-12);  // 2 at 1.4 Hz, 12 at 1.0 Hz

        // A dip at 40 deg: from 35 to 40 the force falls, so the range starts at the dip.
        std::vector<TestResult> dip = results;
        for (TestResult& r : dip)
            if (r.waveform.f_hz == 1.4 && r.waveform.a_deg == 40 && r.waveform.b_deg == 0)
                r.forward_N = 0.2;
        s = analyseSweep(dip);
        QCOMPARE(s.controllable->a_min_deg, 40.0);
        // Side force that does not follow b disqualifies the frequency.
        std::vector<TestResult> scrambled = results;
        double sign = 1;
        for (TestResult& r : scrambled)
            if (r.waveform.b_deg != 0) {
                r.lateral_N = sign * 0.05;
                sign = -sign;
            }
        s = analyseSweep(scrambled);
        QVERIFY(!s.controllable);
    }

    void paperPresetFindsTheRegime()
    {
        const SweepPlan plan = preset("paper");
        const std::vector<TestResult> results = runPlan(plan, 1);
        QCOMPARE(results.size(), plan.gridPoints().size());
        const SweepSummary s = analyseSweep(results);
        qInfo("paper grid, seed 1: %zu tests, best a=%g b=%g f=%g %.4f N, negative %.1f %%, controllable f=%g a %g..%g, "
              "band %g..%g Hz, tank time %.2f h",
              s.tests, s.best.waveform.a_deg, s.best.waveform.b_deg, s.best.waveform.f_hz, s.best.forward_N,
              100 * s.negative_share, s.controllable ? s.controllable->f_hz : 0.0,
              s.controllable ? s.controllable->a_min_deg : 0.0, s.controllable ? s.controllable->a_max_deg : 0.0,
              s.band_f_min_hz, s.band_f_max_hz, s.experiment_time_s / 3600);
        QVERIFY(sameRegime(s.best.waveform, {60, 0, 1.4}));
        QVERIFY(std::abs(s.best.forward_N - 0.55) < 0.04);
        QVERIFY(s.negative_share > 0.5);
        QVERIFY(s.controllable);
        QCOMPARE(s.controllable->f_hz, 1.4);
        QVERIFY(s.controllable->a_min_deg >= 15 && s.controllable->a_min_deg <= 25);
        QCOMPARE(s.controllable->a_max_deg, 60.0);
        QVERIFY(s.controllable->side_follows_b.value_or(false));
        QVERIFY(s.band_f_min_hz >= 1.0 && s.band_f_max_hz <= 1.8);
        // Each test measured five whole cycles; magnitude and angle are those of the means.
        for (const TestResult& r : results) {
            QCOMPARE(r.cycles, 5);
            QVERIFY(std::abs(r.samples - 5.0 / r.waveform.f_hz * 100.0) <= 1.0);
            QVERIFY(std::abs(r.magnitude_N - std::hypot(r.forward_N, r.lateral_N)) < 1e-12);
            QVERIFY(std::abs(r.angle_deg - std::atan2(r.lateral_N, r.forward_N) * 180 / M_PI) < 1e-9);
        }
        // The estimate made before starting is within 10 % of the tank time it took.
        const double estimate = estimatedTimeLeftS(plan, GridDesign(plan).outlook({}));
        QVERIFY2(std::abs(estimate - s.experiment_time_s) < 0.1 * s.experiment_time_s,
                 qPrintable(QString("%1 vs %2").arg(estimate).arg(s.experiment_time_s)));
    }

    void adaptiveMatchesTheGridWithATenthOfTheTests()
    {
        const SweepPlan grid = preset("paper");
        const SweepPlan adaptive = preset("adaptive");
        const std::size_t grid_tests = grid.gridPoints().size();
        for (quint64 seed = 1; seed <= 5; ++seed) {
            const SweepSummary g = analyseSweep(runPlan(grid, seed));
            const SweepSummary a = analyseSweep(runPlan(adaptive, seed));
            qInfo("seed %llu: grid %zu tests best %.4f N (f %g, a %g..%g, band %g..%g); adaptive %zu tests (%.1f %%) "
                  "best a=%g b=%g f=%g %.4f N (f %g, a %g..%g, band %g..%g)",
                  static_cast<unsigned long long>(seed), g.tests, g.best.forward_N, g.controllable->f_hz,
                  g.controllable->a_min_deg, g.controllable->a_max_deg, g.band_f_min_hz, g.band_f_max_hz, a.tests,
                  100.0 * a.tests / grid_tests, a.best.waveform.a_deg, a.best.waveform.b_deg, a.best.waveform.f_hz,
                  a.best.forward_N, a.controllable ? a.controllable->f_hz : 0.0,
                  a.controllable ? a.controllable->a_min_deg : 0.0, a.controllable ? a.controllable->a_max_deg : 0.0,
                  a.band_f_min_hz, a.band_f_max_hz);
            QVERIFY(a.tests <= grid_tests / 10);
            QVERIFY(std::abs(a.best.forward_N - g.best.forward_N) <= 0.05 * g.best.forward_N);
            QVERIFY(sameRegime(a.best.waveform, g.best.waveform));
            QVERIFY(a.controllable && g.controllable);
            QCOMPARE(a.controllable->f_hz, g.controllable->f_hz);
            QCOMPARE(a.controllable->a_min_deg, g.controllable->a_min_deg);
            QCOMPARE(a.controllable->a_max_deg, g.controllable->a_max_deg);
            QCOMPARE(a.band_f_min_hz, g.band_f_min_hz);
            QCOMPARE(a.band_f_max_hz, g.band_f_max_hz);
            QVERIFY(a.controllable->side_follows_b.value_or(false));
        }
    }

    void resumedRunEqualsAnUninterruptedOne()
    {
        for (const SweepPlan& plan : {smallPlan(), preset("adaptive")}) {
            const std::vector<TestResult> whole = runPlan(plan, 3);
            const std::vector<TestResult> first = runPlan(plan, 3, {}, 23);
            QCOMPARE(first.size(), std::size_t(23));
            const std::vector<TestResult> rest = runPlan(plan, 3, first);
            QCOMPARE(rest.size(), whole.size());
            double worst = 0;
            for (std::size_t i = 0; i < whole.size(); ++i) {
                QVERIFY(sameRegime(rest[i].waveform, whole[i].waveform));
                QCOMPARE(rest[i].samples, whole[i].samples);
                worst = std::max({worst, std::abs(rest[i].forward_N - whole[i].forward_N),
                                  std::abs(rest[i].lateral_N - whole[i].lateral_N),
                                  std::abs(rest[i].forward_sd_N - whole[i].forward_sd_N)});
            }
            qInfo("%s: %zu tests, resumed after 23: largest difference %.3g N", qPrintable(plan.name), whole.size(), worst);
            // Within a small part of one sensor count (see tst_sweep_cli: the restarted clock can
            // round one sample of a test to the neighbouring count).
            QVERIFY(worst < 1e-3);  // a tenth of the FT300's 0.01 N resolution
        }
    }

    void pauseAndAbortCentreTheTail()
    {
        Bench bench(2);
        const SweepPlan plan = smallPlan();
        GridDesign design(plan);
        SweepRunner runner(bench.rig, plan, design);
        std::size_t paused_at = 0;
        runner.setCallbacks({[&](const TestResult& r, QString*) {
                                 if (r.index == 4)
                                     runner.pause();
                                 return true;
                             },
                             {},
                             {}});
        bench.loop.addConsumer(&runner);
        QString error;
        QVERIFY(bench.loop.runUntil([&](const ProcessedSample&) { return runner.state() == SweepRunner::State::Paused; }, &error));
        paused_at = runner.results().size();
        QCOMPARE(paused_at, std::size_t(5));
        // Paused: the tail holds theta = 0 within a few samples and nothing is measured.
        int held = 0;
        QVERIFY(bench.loop.runUntil([&](const ProcessedSample& s) {
            held = s.raw.waveform == TailWaveform{} ? held + 1 : 0;
            return held >= 300;
        }, &error));
        QCOMPARE(runner.results().size(), paused_at);
        runner.resume();
        QVERIFY(bench.loop.runUntil([&](const ProcessedSample&) { return runner.results().size() >= 8; }, &error));
        // The test after the pause repeats none: indices run on.
        for (std::size_t i = 0; i < runner.results().size(); ++i)
            QCOMPARE(runner.results()[i].index, quint64(i));
        runner.abort();
        QVERIFY(bench.loop.runUntil([&](const ProcessedSample&) { return runner.finished(); }, &error));
        QCOMPARE(runner.state(), SweepRunner::State::Aborted);
        QVERIFY(bench.loop.runUntil([&](const ProcessedSample& s) { return s.raw.waveform == TailWaveform{}; }, &error));
    }

    void aRefusedCommandFailsWithTheTailCentred()
    {
        Bench bench(1);
        SweepPlan plan = smallPlan();
        plan.limits.speed_limit_deg_hz = 200;  // the plan allows what the rig refuses
        GridDesign design(plan);
        SweepRunner runner(bench.rig, plan, design);
        QString error;
        QVERIFY(!runner.run(bench.loop, &error));
        QVERIFY2(error.contains("speed limit"), qPrintable(error));
        QVERIFY(bench.loop.runUntil([&](const ProcessedSample& s) { return s.raw.waveform == TailWaveform{}; }, &error));
    }

    void journalSurvivesATornLine()
    {
        QTemporaryDir dir;
        SweepSession session;
        QString error;
        QVERIFY2(session.create(dir.path(), {{"plan", smallPlan().toJson()}}, &error), qPrintable(error));
        for (quint64 i = 0; i < 3; ++i) {
            TestResult r;
            r.index = i;
            r.waveform = {20, 0, 1.4};
            r.forward_N = 0.1 * i;
            QVERIFY(session.append(r, &error));
        }
        QVERIFY(session.close(&error));
        {
            QFile journal(dir.filePath("journal.jsonl"));
            QVERIFY(journal.open(QIODevice::Append));
            journal.write("{\"test\":3,\"a_deg\":20,\"b_d");  // killed mid-write
        }
        SweepSession again;
        QVERIFY2(again.resume(dir.path(), &error), qPrintable(error));
        QCOMPARE(again.completed().size(), std::size_t(3));
        QCOMPARE(again.completed()[2].forward_N, 0.2);
        QCOMPARE(again.samplesPath(), dir.filePath("samples.csv"));  // none written yet
        TestResult r;
        r.index = 3;
        QVERIFY(again.append(r, &error));
        QVERIFY(again.close(&error));
        SweepSession third;
        QVERIFY(third.resume(dir.path(), &error));
        QCOMPARE(third.completed().size(), std::size_t(4));
        QVERIFY(!SweepSession().create(dir.path(), {}, &error));
        QVERIFY2(error.contains("already holds a session"), qPrintable(error));
    }

    // A new sweep or step test never writes into a folder that holds another session: the
    // sweep's metadata.json and results.csv would replace a step test's, and a step test's
    // metadata.json a sweep's. Both refuse with the file found and write nothing; the step test
    // refuses before its tare.
    void aNewSessionNeverWritesOverAnother()
    {
        QTemporaryDir dir;
        const QByteArray step_metadata = "{\"command\": \"step\"}\n", step_samples = "# a step test\nt_s\n0\n";
        for (const auto& [name, text] : {std::pair{"metadata.json", step_metadata}, std::pair{"samples.csv", step_samples}}) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        }
        const auto contents = [&](const char* name) {
            QFile f(dir.filePath(name));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(missing)");
        };
        QString error;
        QVERIFY(!SweepSession().create(dir.path(), {{"plan", smallPlan().toJson()}}, &error));
        QCOMPARE(error, dir.path() + ": already holds a session (metadata.json); a new sweep would write over it");
        QCOMPARE(contents("metadata.json"), step_metadata);
        QCOMPARE(contents("samples.csv"), step_samples);
        QVERIFY(!QFile::exists(dir.filePath("results.csv")) && !QFile::exists(dir.filePath("journal.jsonl")));

        // A sweep's folder: a step test into it refuses before its tare.
        QTemporaryDir sweep_dir;
        SweepSession sweep;
        QVERIFY2(sweep.create(sweep_dir.path(), {{"plan", smallPlan().toJson()}}, &error), qPrintable(error));
        QVERIFY(sweep.close(&error));
        QFile sweep_metadata(sweep_dir.filePath("metadata.json"));
        QVERIFY(sweep_metadata.open(QIODevice::ReadOnly));
        const QByteArray sweep_before = sweep_metadata.readAll();
        sweep_metadata.close();
        Bench bench(1);
        const TareOffsets tare_before = bench.pipeline.tare();
        ProfileJobSpec spec;
        spec.command = "step";
        spec.dir = sweep_dir.path();
        spec.profile = [](double t) { return TailWaveform{t < 1.0 ? 20.0 : 40.0, 0.0, 1.4}; };
        spec.duration_s = 2.0;
        spec.tare_s = 1.0;
        ProfileJob job(spec);
        QVERIFY(!job.run(bench.loop, nullptr, &error));
        QCOMPARE(error, sweep_dir.path() + ": already holds a session (metadata.json); a new run would write over it");
        QVERIFY(!job.hasSamplesFile());
        QVERIFY(sweep_metadata.open(QIODevice::ReadOnly));
        QCOMPARE(sweep_metadata.readAll(), sweep_before);
        QVERIFY(!QFile::exists(sweep_dir.filePath("samples.csv")));
        QVERIFY(bench.pipeline.tare().offset == tare_before.offset);  // no tare was taken
    }

    void modulationProfilesAreThePapers()
    {
        const ModulationProfile amp = ModulationProfile::amplitude();
        QCOMPARE(amp.at(0).a_deg, 20.0);
        QVERIFY(std::abs(amp.at(50).a_deg - 60.0) < 1e-9);   // sin(2 pi 0.005 * 50) = 1
        QVERIFY(std::abs(amp.at(100).a_deg - 20.0) < 1e-9);
        QCOMPARE(amp.at(37).b_deg, 0.0);
        QCOMPARE(amp.at(37).f_hz, 1.4);
        const ModulationProfile both = ModulationProfile::amplitudeOffset();
        QVERIFY(std::abs(both.at(125).b_deg - 20.0) < 1e-9);  // sin(2 pi 0.002 * 125) = 1
        RigLimits limits;
        for (double t = 0; t < both.duration_s; t += 0.01)
            QVERIFY2(limits.allows(both.at(t)), qPrintable(limits.check(both.at(t))));
        QCOMPARE(both.check(limits), QString());
        ModulationProfile wide = amp;
        wide.a_swing_deg = 45;
        QVERIFY(wide.check(limits).contains("a = 65"));
        ModulationProfile off = both;
        off.b_amp_deg = 50;
        QVERIFY(off.check(limits).contains("--b-amp"));
    }

    void stepProfileAndLevels()
    {
        StepProfile step;
        step.kind = StepProfile::Kind::Offset;
        step.from = 0;
        step.to = -20;
        step.operating_point = {40, 0, 1.4};
        step.pre_s = 4;
        step.post_s = 6;
        step.repeats = 2;
        QCOMPARE(step.at(3.9).b_deg, 0.0);
        QCOMPARE(step.at(4.0).b_deg, -20.0);
        QCOMPARE(step.at(10.5).b_deg, 0.0);
        QCOMPARE(step.at(14.5).b_deg, -20.0);
        QCOMPARE(step.at(14.5).a_deg, 40.0);
        QCOMPARE(step.check(RigLimits{}), QString());
        step.to = -25;
        QVERIFY(step.check(RigLimits{}).startsWith("--to"));
        step.to = -20;

        Bench bench(1);
        ProfileRunner runner(bench.rig, [&](double t) { return step.at(t); }, step.durationS());
        StepLevelMeter meter(step);
        bench.loop.addConsumer(&meter);
        QString error;
        QVERIFY2(runner.run(bench.loop, &error), qPrintable(error));
        QCOMPARE(runner.samples(), quint64(2000));
        const std::vector<StepLevels> levels = meter.levels();
        QCOMPARE(levels.size(), std::size_t(2));
        for (const StepLevels& l : levels) {
            // The paper's angle gain: -0.866 deg per deg of offset.
            QVERIFY2(std::abs(l.angle_before_deg) < 4.0, qPrintable(QString::number(l.angle_before_deg)));
            QVERIFY2(std::abs(l.angle_after_deg - 17.3) < 4.0, qPrintable(QString::number(l.angle_after_deg)));
            QVERIFY(std::abs(l.magnitude_before_N - 0.365) < 0.05);
        }
    }
};

QTEST_GUILESS_MAIN(TestExperiments)
#include "tst_experiments.moc"
