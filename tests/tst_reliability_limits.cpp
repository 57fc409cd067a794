// Limits never crossed: random sequences of commands through every host path that reaches the
// servo (direct rig commands checked with RigLimits, the sweep runner with random plans, the
// tracking controllers with random gains and references) never make the rig be asked for a
// waveform outside its limits. The rig is wrapped in LimitCheckingRig, which checks what it is
// asked, not what the simulator underneath accepted. Fixed seeds: a failure reproduces.
#include <QJsonArray>
#include <QJsonObject>
#include <QTest>
#include <cmath>
#include <limits>
#include <random>

#include "control/tracking_runner.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_runner.h"
#include "experiments/test_design.h"
#include "rig/acquisition.h"
#include "rig/pipeline.h"
#include "rig/sim/sim_rig.h"
#include "tst_reliability_support.h"

using namespace finlab;
using finlab::reliability::LimitCheckingRig;

namespace {

// A rig with random limits no looser than the default ones (a user may narrow them).
RigLimits randomLimits(std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    RigLimits l;
    if (u(rng) < 0.5)
        return l;
    l.b_max_deg = 5.0 + 15.0 * u(rng);
    l.amplitude_sum_max_deg = 20.0 + 40.0 * u(rng);
    l.speed_limit_deg_hz = 20.0 + 64.0 * u(rng);
    l.f_max_hz = 2.0 + 18.0 * u(rng);
    return l;
}

// Waveforms inside, at the edges of and across the given limits, with the odd non-finite value.
TailWaveform randomWaveform(std::mt19937_64& rng, const RigLimits& l)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double b = (2.0 * u(rng) - 1.0) * 1.2 * l.b_max_deg;
    const double f = -0.05 * l.f_max_hz + 1.15 * l.f_max_hz * u(rng);
    TailWaveform w{l.maxAmplitude(b, f) * 1.15 * u(rng), b, f};
    const double r = u(rng);
    if (r < 0.03)
        w.a_deg = std::numeric_limits<double>::quiet_NaN();
    else if (r < 0.06)
        w.f_hz = std::numeric_limits<double>::infinity();
    else if (r < 0.1)
        w.a_deg = -1.0 - 10.0 * u(rng);
    else if (r < 0.2)
        w.a_deg = l.amplitude_sum_max_deg * 1.5 * u(rng);  // anything, the coupled limits decide
    return w;
}

struct Bench {
    explicit Bench(SimRigConfig config) : sim(config), rig(sim), loop(rig, pipeline)
    {
        QString e;
        if (!rig.open(&e) || !loop.tare(1.0, &e))
            qFatal("bench: %s", qPrintable(e));
    }
    SimRig sim;
    LimitCheckingRig rig;
    AcquisitionPipeline pipeline;
    AcquisitionLoop loop;
};

SimRigConfig simConfig(quint64 seed, const RigLimits& limits)
{
    SimRigConfig c;
    c.seed = seed;
    c.limits = limits;
    return c;
}

QJsonObject rangeJson(double from, double to, double step) { return {{"from", from}, {"to", to}, {"step", step}}; }

// A random plan: mostly small valid grids, sometimes out of range, empty, or with looser limits.
QJsonObject randomPlanJson(std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double a0 = 2.0 + 45.0 * u(rng), b0 = -18.0 + 30.0 * u(rng), f0 = 0.3 + 2.5 * u(rng);
    QJsonObject o{{"a_deg", rangeJson(a0, a0 + 25.0 * u(rng), 5.0 + 10.0 * u(rng))},
                  {"b_deg", rangeJson(b0, b0 + 10.0 * u(rng), 4.0 + 6.0 * u(rng))},
                  {"f_Hz", rangeJson(f0, f0 + 2.0 * u(rng), 0.4 + 1.0 * u(rng))},
                  {"cycles_per_test", 1 + static_cast<int>(3 * u(rng))},
                  {"settling_cycles", static_cast<int>(2 * u(rng))},
                  {"min_settling_s", 0.5 * u(rng)},
                  {"ordering", u(rng) < 0.5 ? "serpentine" : "raster"}};
    if (u(rng) < 0.3)
        o["strategy"] = "adaptive";
    if (u(rng) < 0.25) {
        QJsonObject limits;
        limits["speed_limit_deg_Hz"] = 10.0 + 120.0 * u(rng);  // looser than the rig's at times
        if (u(rng) < 0.5)
            limits["amplitude_sum_max_deg"] = 20.0 + 50.0 * u(rng);
        o["limits"] = limits;
    }
    return o;
}

}  // namespace

class TestReliabilityLimits : public QObject {
    Q_OBJECT

private slots:
    // The simulator as the last line: a random sequence of commands, each checked with
    // RigLimits first as every command path does; whatever the sequence, the angle the servo is
    // commanded stays inside |theta| <= a + |b| <= amplitude_sum_max and the waveform in force
    // is always an allowed one.
    void randomRigCommandsStayInsideTheLimits()
    {
        std::mt19937_64 rng(101);
        std::size_t sent = 0, refused = 0, samples = 0;
        for (int run = 0; run < 8; ++run) {
            const RigLimits limits = randomLimits(rng);
            Bench bench(simConfig(200 + run, limits));
            std::uniform_int_distribution<int> ticks(1, 60);
            for (int step = 0; step < 60; ++step) {
                const TailWaveform w = randomWaveform(rng, limits);
                if (step % 13 == 12) {
                    bench.rig.centre();
                } else if (limits.check(w).isEmpty()) {
                    QString error;
                    QVERIFY2(bench.rig.setWaveform(w, &error), qPrintable(error));
                    ++sent;
                } else {
                    ++refused;
                }
                const int n = ticks(rng);
                int seen = 0;
                QString error;
                QVERIFY(bench.loop.runUntil([&](const ProcessedSample& s) {
                    ++samples;
                    if (!limits.allows(s.raw.waveform) || !limits.checkAngle(s.raw.theta_deg).isEmpty()
                        || std::abs(bench.sim.servoAngleDeg()) > limits.amplitude_sum_max_deg + 1e-6)
                        qFatal("outside the limits at t = %g s: a=%g b=%g f=%g theta=%g servo=%g", s.raw.t_s,
                               s.raw.waveform.a_deg, s.raw.waveform.b_deg, s.raw.waveform.f_hz, s.raw.theta_deg,
                               bench.sim.servoAngleDeg());
                    return ++seen >= n;
                }, &error));
            }
            QVERIFY2(bench.rig.violations().isEmpty(), qPrintable(bench.rig.violations().join("\n")));
            // The simulator refuses what the check refuses, whatever the caller does.
            for (int i = 0; i < 200; ++i) {
                const TailWaveform w = randomWaveform(rng, limits);
                QString why;
                QCOMPARE(bench.sim.setWaveform(w, &why), limits.allows(w));
            }
        }
        qInfo("%zu commands sent, %zu refused by the check, %zu samples inspected", sent, refused, samples);
        QVERIFY(sent > 100 && refused > 100);
    }

    // Random plans, valid and invalid, read as `finlab sweep` reads them (against the rig's
    // limits); every accepted one runs (its first tests) on a rig that records what it is asked.
    void randomPlansNeverAskForAWaveformOutsideTheLimits()
    {
        std::mt19937_64 rng(202);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        int accepted = 0, refused = 0;
        std::size_t tests = 0, commands = 0;
        for (int i = 0; i < 40; ++i) {
            const RigLimits limits = u(rng) < 0.7 ? RigLimits{} : randomLimits(rng);
            const QJsonObject json = randomPlanJson(rng);
            SweepPlan plan;
            QString error;
            if (!SweepPlan::fromJson(json, limits, &plan, &error)) {
                QVERIFY(!error.isEmpty());
                ++refused;
                continue;
            }
            ++accepted;
            for (const TailWaveform& w : plan.gridPoints())
                QVERIFY2(limits.allows(w), qPrintable(limits.check(w)));
            Bench bench(simConfig(300 + i, limits));
            const auto design = makeDesign(plan);
            SweepRunner runner(bench.rig, plan, *design);
            runner.setCallbacks({[&](const TestResult& r, QString*) {
                                     if (r.index >= 3)  // a few tests each: the transitions matter
                                         runner.abort();
                                     return true;
                                 },
                                 {},
                                 {}});
            QVERIFY2(runner.run(bench.loop, &error), qPrintable(error));
            QVERIFY2(bench.rig.violations().isEmpty(), qPrintable(bench.rig.violations().join("\n")));
            QCOMPARE(bench.rig.last(), TailWaveform{});  // centred at the end
            tests += runner.results().size();
            commands += bench.rig.commands();
        }
        qInfo("%d plans accepted, %d refused; %zu tests, %zu waveform commands checked", accepted, refused, tests,
              commands);
        QVERIFY(accepted >= 10 && refused >= 5);
        QVERIFY(tests >= 40);
    }

    // The tracking controllers with random gains, references, offsets, frequencies, control
    // periods, anti-windup and Smith predictors. The offset and frequency go through the check
    // `finlab track` makes before it starts; the amplitude is the controller's own business.
    void randomTrackingControllersStayInsideTheLimits()
    {
        std::mt19937_64 rng(303);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        int runs = 0, skipped = 0, saturated_runs = 0;
        std::size_t commands = 0;
        for (int i = 0; i < 24; ++i) {
            TrackingConfig c;
            c.limits = randomLimits(rng);
            c.b_deg = -25.0 + 50.0 * u(rng);
            c.f_hz = 0.2 + 6.0 * u(rng);
            if (!c.limits.check({0.0, c.b_deg, c.f_hz}).isEmpty()) {
                ++skipped;  // `finlab track` refuses these offsets and frequencies
                continue;
            }
            // The simulated fin gives up to some 0.6 N forward: references beyond it saturate.
            const double hi = -0.2 + (u(rng) < 0.8 ? 0.8 : 3.0) * u(rng);
            const QString spec = u(rng) < 0.5
                ? QStringLiteral("step:from=0,to=%1,at=%2").arg(hi).arg(2.0 * u(rng))
                : QStringLiteral("half-sine:min=0,max=%1,period=%2").arg(std::max(hi, 0.0)).arg(1.0 + 8.0 * u(rng));
            QString error;
            QVERIFY2(ForceReference::parse(spec, &c.reference, &error), qPrintable(spec + ": " + error));
            // Gains from gentle to absurd (deg/N, deg/(N s), deg s/N): the output bound must hold
            // whatever the loop does.
            c.pid.gains = {std::pow(10.0, 3.5 * u(rng)), u(rng) < 0.2 ? 0.0 : std::pow(10.0, 3.5 * u(rng)),
                           u(rng) < 0.5 ? 0.0 : std::pow(10.0, -1.0 + 2.5 * u(rng))};
            c.pid.anti_windup = u(rng) < 0.5 ? AntiWindup::BackCalculation : AntiWindup::Clamping;
            c.pid.u_max = c.limits.maxAmplitude(c.b_deg, c.f_hz);
            c.estimate = u(rng) < 0.5 ? ThrustEstimate::FullCycle : ThrustEstimate::HalfCycle;
            c.control_period_s = u(rng) < 0.3 ? 0.0 : 0.01 + 0.5 * u(rng);
            if (u(rng) < 0.3) {
                FopdtPlant m;
                m.K = 0.01 + 0.5 * u(rng);
                m.tau_s = 0.05 + 1.0 * u(rng);
                m.L_s = 0.5 * u(rng);
                c.smith = m;
            }
            c.duration_s = 10.0;
            Bench bench(simConfig(400 + i, c.limits));
            TrackingRunner runner(bench.rig, c);
            bench.loop.addConsumer(&runner);
            QVERIFY(bench.loop.runUntil([&](const ProcessedSample&) { return runner.finished(); }, &error));
            QVERIFY2(!runner.failed(), qPrintable(runner.error()));
            runner.stop();
            QVERIFY2(bench.rig.violations().isEmpty(), qPrintable(spec + ": " + bench.rig.violations().join("\n")));
            QCOMPARE(bench.rig.last(), TailWaveform{});
            for (const TrackingRow& row : runner.rows())
                QVERIFY(row.a_deg >= 0.0 && row.a_deg <= c.limits.maxAmplitude(c.b_deg, c.f_hz) + 1e-9);
            saturated_runs += runner.metrics().saturated_s > 0.0 ? 1 : 0;
            commands += bench.rig.commands();
            ++runs;
        }
        qInfo("%d tracking runs (%d with saturation), %d refused before start; %zu amplitude commands checked", runs,
              saturated_runs, skipped, commands);
        QVERIFY(runs >= 10 && saturated_runs >= 2 && commands > 50 * std::size_t(runs));
    }
};

QTEST_GUILESS_MAIN(TestReliabilityLimits)
#include "tst_reliability_limits.moc"
