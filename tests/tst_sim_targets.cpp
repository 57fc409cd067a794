// The simulated tank against the paper (docs: PAPER-TARGETS items 1-4, 6 and 10), measured
// through the application's own pipeline: tare, torque mapping, cycle averager.
#include <QtTest>
#include <cmath>
#include <complex>
#include <numbers>

#include "identification/fopdt_fit.h"
#include "rig/acquisition.h"
#include "rig/sim/sim_rig.h"
#include "signal/cycle_averager.h"

using namespace finlab;

namespace {

struct Measured {
    double forward = 0, lateral = 0;
};

// One rig, tared once, then held waveforms measured as the paper did: settle, then the mean over
// `cycles` whole cycles.
class Bench {
public:
    explicit Bench(SimRigConfig config = {}) : rig_(config), loop_(rig_, pipeline_)
    {
        QString error;
        QVERIFY(rig_.open(&error));
        QVERIFY(loop_.tare(5.0, &error));
    }

    Measured hold(const TailWaveform& w, double cycles = 5.0)
    {
        QString error;
        if (!rig_.setWaveform(w, &error))
            qFatal("%s", qPrintable(error));
        const double t_settle = loop_.last().raw.t_s + std::max(2.0 / w.f_hz, 1.0);
        loop_.runUntil([&](const ProcessedSample& s) { return s.raw.t_s >= t_settle; }, &error);
        CycleAverager fwd(cycles), lat(cycles);
        loop_.runUntil([&](const ProcessedSample& s) {
            fwd.add(s.raw.t_s, s.raw.phase_cycles, s.forward_N);
            lat.add(s.raw.t_s, s.raw.phase_cycles, s.lateral_N);
            return fwd.valid();
        }, &error);
        return {fwd.mean(), lat.mean()};
    }

    // Runs for `seconds`, calling `each` on every processed sample.
    template <typename F>
    void run(double seconds, F each)
    {
        QString error;
        const double t_end = loop_.last().raw.t_s + seconds;
        loop_.runUntil([&](const ProcessedSample& s) {
            each(s);
            return s.raw.t_s >= t_end - 1e-9;
        }, &error);
    }

    SimRig& rig() { return rig_; }

private:
    SimRig rig_;
    AcquisitionPipeline pipeline_;
    AcquisitionLoop loop_;
};

double amplitudeAt(const std::vector<double>& x, double f, double rate)
{
    std::complex<double> acc = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
        acc += x[k] * std::polar(1.0, -2.0 * std::numbers::pi * f * k / rate);
    return 2.0 * std::abs(acc) / x.size();
}

}  // namespace

class TestSimTargets : public QObject {
    Q_OBJECT
private slots:
    // Items 1 and 2: over a paper-like grid the forward force is mostly negative, and the
    // largest mean forward force is at f = 1.4 Hz, a = 60, b = 0.
    void gridIsMostlyNegativeAndPeaksAtThePaperRegime()
    {
        Bench bench;
        const RigLimits limits;
        int tests = 0, negative = 0;
        TailWaveform best;
        double best_force = -1e9;
        for (double b = -20; b <= 20; b += 10)
            for (double a = 10; a <= 60 - std::abs(b) + 1e-9; a += 10)
                for (int i = 0; ; ++i) {
                    const double f = 0.2 + 0.4 * i;
                    const TailWaveform w{a, b, f};
                    if (!limits.allows(w)) break;
                    bench.rig().beginTest(tests);
                    const Measured m = bench.hold(w);
                    ++tests;
                    negative += m.forward < 0;
                    if (m.forward > best_force) {
                        best_force = m.forward;
                        best = w;
                    }
                }
        qInfo("grid: %d tests, %d negative (%.0f %%), best %.3f N at a=%g b=%g f=%g", tests, negative,
              100.0 * negative / tests, best_force, best.a_deg, best.b_deg, best.f_hz);
        QVERIFY(tests > 150);
        QVERIFY(negative > tests / 2);
        QCOMPARE(best.a_deg, 60.0);
        QCOMPARE(best.b_deg, 0.0);
        QVERIFY(std::abs(best.f_hz - 1.4) < 1e-9);
        QVERIFY(std::abs(best_force - 0.551) < 0.05);
    }

    // Item 3: at 1.4 Hz and a > 20 deg forward rises about linearly with a, the side force
    // follows b, and the two are decoupled.
    void controllableRegimeIsLinearAndDecoupled()
    {
        Bench bench;
        std::vector<double> as, fs;
        for (double a = 20; a <= 60; a += 5) {
            as.push_back(a);
            fs.push_back(bench.hold({a, 0, 1.4}).forward);
        }
        const double n = as.size();
        double ma = 0, mf = 0;
        for (std::size_t i = 0; i < as.size(); ++i) { ma += as[i] / n; mf += fs[i] / n; }
        double saf = 0, saa = 0, sff = 0;
        for (std::size_t i = 0; i < as.size(); ++i) {
            saf += (as[i] - ma) * (fs[i] - mf);
            saa += (as[i] - ma) * (as[i] - ma);
            sff += (fs[i] - mf) * (fs[i] - mf);
        }
        const double r2 = saf * saf / (saa * sff), slope = saf / saa;
        qInfo("forward vs a at 1.4 Hz: slope %.5f N/deg, R^2 %.4f", slope, r2);
        QVERIFY(r2 > 0.98);
        QVERIFY(std::abs(slope - 0.00912) < 0.0025);

        std::vector<double> lateral, forward;
        for (double b = -20; b <= 20; b += 5) {
            const Measured m = bench.hold({40, b, 1.4});
            lateral.push_back(m.lateral);
            forward.push_back(m.forward);
        }
        for (std::size_t i = 1; i < lateral.size(); ++i)
            QVERIFY2(lateral[i] < lateral[i - 1], "side force must follow the offset");
        QVERIFY(lateral.front() > 0.08 && lateral.back() < -0.08);
        const auto [lo, hi] = std::minmax_element(forward.begin(), forward.end());
        QVERIFY2((*hi - *lo) / *hi < 0.12, "forward force must barely depend on b");
    }

    // Item 4: each fin preset's force at the best regime is the paper's.
    void finPresetsReproduceTheFinTable()
    {
        for (const FinPreset& fin : finPresets()) {
            SimRigConfig config;
            config.fin = fin;
            Bench bench(config);
            const double force = bench.hold({60, 0, 1.4}, 20).forward;
            qInfo("%s: %.4f N (paper %.4f N)", qPrintable(fin.name), force, fin.best_force_N);
            QVERIFY2(std::abs(force - fin.best_force_N) < 0.015 + 0.03 * fin.best_force_N, qPrintable(fin.name));
        }
        QVERIFY(!findFinPreset("polyester-1.524-large")->swims);
        QCOMPARE(defaultFinPreset().name, QString("polyester-1.016-large"));
    }

    // Item 6: 60 deg symmetric flapping, 10 s: side force swings at f around zero, forward force
    // has a positive mean and varies at 2f.
    void rawSignalsArePeriodicAsInFigure3()
    {
        Bench bench;
        bench.hold({60, 0, 1.4});
        std::vector<double> fwd, lat;
        double last_fc = NAN, last_lc = NAN;
        bench.run(10.0, [&](const ProcessedSample& s) {
            fwd.push_back(s.forward_N);
            lat.push_back(s.lateral_N);
            last_fc = s.forward_cycle_N;
            last_lc = s.lateral_cycle_N;
        });
        const double f = 1.4, rate = 100.0;
        qInfo("lateral |f| %.3f |2f| %.3f; forward |f| %.3f |2f| %.3f; cycle means %.3f / %.3f",
              amplitudeAt(lat, f, rate), amplitudeAt(lat, 2 * f, rate), amplitudeAt(fwd, f, rate),
              amplitudeAt(fwd, 2 * f, rate), last_fc, last_lc);
        QVERIFY(amplitudeAt(lat, f, rate) > 0.5);
        QVERIFY(amplitudeAt(lat, f, rate) > 5 * amplitudeAt(lat, 2 * f, rate));
        QVERIFY(amplitudeAt(fwd, 2 * f, rate) > 3 * amplitudeAt(fwd, f, rate));
        QVERIFY(last_fc > 0.4);
        QVERIFY(std::abs(last_lc) < 0.05);
    }

    // Item 10: amplitude steps 0 -> 40 deg at 1.4 Hz, seen through the cycle average and fitted
    // by the application's FOPDT fitter (two-point start, then Levenberg-Marquardt), come out
    // within 20 % of the paper's K = 0.00912 N/deg, L = 0.28 s, tau = 0.34 s, for several seeds.
    void amplitudeStepMatchesThePaperFopdt()
    {
        for (quint64 seed : {1, 2, 3}) {
            SimRigConfig config;
            config.seed = seed;
            Bench bench(config);
            StepRecord record;
            record.source = "sim";
            auto take = [&](const ProcessedSample& s) {
                if (std::isnan(s.forward_cycle_N)) return;
                record.t.push_back(s.raw.t_s);
                record.u.push_back(s.raw.waveform.a_deg);
                record.y.push_back(s.forward_cycle_N);
            };
            QString error;
            QVERIFY(bench.rig().setWaveform({0, 0, 1.4}, &error));
            bench.run(3.0, take);
            for (int r = 0; r < 5; ++r) {
                QVERIFY(bench.rig().setWaveform({40, 0, 1.4}, &error));
                bench.run(4.0, take);
                QVERIFY(bench.rig().setWaveform({0, 0, 1.4}, &error));
                bench.run(4.0, take);
            }
            FopdtFitResult fit;
            QVERIFY2(fitFopdt({record}, {}, &fit, &error), qPrintable(error));
            const FopdtModel& m = fit.model;
            qInfo("seed %llu amplitude steps: K %.5f N/deg, L %.3f s, tau %.3f s (%zu steps)", seed, m.K, m.L_s,
                  m.tau_s, fit.steps);
            QCOMPARE(fit.steps, std::size_t(10));
            QVERIFY(std::abs(m.K - 0.00912) < 0.2 * 0.00912);
            QVERIFY(std::abs(m.L_s - 0.28) < 0.2 * 0.28);
            QVERIFY(std::abs(m.tau_s - 0.34) < 0.2 * 0.34);
        }
    }

    void sameSeedSameSamplesAndTestsReseed()
    {
        auto run = [](quint64 seed, quint64 test) {
            SimRigConfig c;
            c.seed = seed;
            SimRig rig(c);
            QString e;
            rig.open(&e);
            rig.beginTest(test);
            rig.setWaveform({30, 5, 1.0}, &e);
            std::vector<Sample> out;
            for (int i = 0; i < 50; ++i) rig.read(out, 100, &e);
            return out.back().wrench;
        };
        QCOMPARE(run(4, 0), run(4, 0));
        QVERIFY(run(4, 0) != run(5, 0));
        QVERIFY(run(4, 0) != run(4, 1));
    }

    void refusesCommandsOutsideTheLimitsAndKeepsTheSampleClock()
    {
        SimRig rig;
        QString e;
        QVERIFY(rig.open(&e));
        QVERIFY(!rig.setWaveform({90, 0, 1}, &e));
        QVERIFY(e.contains("a = 90"));
        std::vector<Sample> out;
        out.reserve(360000);
        rig.setWaveform({60, 0, 1.4}, &e);
        while (out.size() < 360000)  // an hour of samples
            QVERIFY(rig.read(out, 10, &e));
        QVERIFY(std::abs(out.back().t_s - 3599.99) < 1e-6);
        rig.close();
        QVERIFY(!rig.read(out, 10, &e));
    }

    // A tow (the simulated UR5): the body's drag -c v^2 at a steady speed, the fish's mass
    // against the ramps (m = 2 N / g, 0.5 m/s^2), nothing once it has stopped by itself; a
    // stop ends it early, and a tow outside the speed or the tank's length is refused.
    void aTowDragsTheBodyAndStopsByItself()
    {
        SimRigConfig c;
        c.noise = false;
        SimRig rig(c);
        QString e;
        QVERIFY(rig.open(&e));
        QVERIFY(rig.canTow());
        std::vector<Sample> still;
        QVERIFY(rig.read(still, 10, &e));
        const double L = c.sensor.bar_length_m;
        // Forward and side force from the torques (0.001 N m counts: 0.0067 N), the tail centred.
        auto forces = [&](int n) {
            std::vector<Sample> out;
            while (static_cast<int>(out.size()) < n)
                rig.read(out, 10, &e);
            std::vector<std::pair<double, double>> f;
            for (const Sample& s : out)
                f.push_back({-(s.wrench[My] - still[0].wrench[My]) / L, (s.wrench[Mx] - still[0].wrench[Mx]) / L});
            return f;
        };
        const double mass = 2.0 / 9.81, drag = 1.0, tolerance = 0.0075;  // one torque count: 0.0067 N
        QVERIFY2(rig.tow({{0.2, 0, 0}, 1.5}, &e), qPrintable(e));  // 0.3 m: the whole tank
        const auto towed = forces(300);                             // 3 s
        QVERIFY2(std::abs(towed[19].first - (-mass * 0.5 - drag * 0.1 * 0.1)) < tolerance, qPrintable(QString::number(towed[19].first)));
        for (int k = 60; k < 145; ++k)  // 0.6 .. 1.45 s: at 0.2 m/s
            QVERIFY2(std::abs(towed[k].first - (-drag * 0.04)) < tolerance, qPrintable(QString("%1: %2").arg(k).arg(towed[k].first)));
        QVERIFY(std::abs(towed[169].first - (mass * 0.5 - drag * 0.1 * 0.1)) < tolerance);  // slowing down
        for (int k = 200; k < 300; ++k)
            QVERIFY(std::abs(towed[k].first) < tolerance && std::abs(towed[k].second) < tolerance);

        QVERIFY(rig.tow({{0, 0.1, 0}, 3.0}, &e));  // sideways, stopped after 1 s
        const auto sideways = forces(100);
        QVERIFY(std::abs(sideways[80].second - (-drag * 0.01)) < tolerance && std::abs(sideways[80].first) < tolerance);
        rig.stopTow();
        const auto stopped = forces(100);
        QVERIFY(std::abs(stopped[10].second - mass * 0.5 + drag * 0.06 * 0.06) < tolerance);
        QVERIFY(std::abs(stopped[50].second) < tolerance);

        QVERIFY(!rig.tow({{0.3, 0, 0}, 1}, &e));
        QVERIFY2(e.contains("0.3 m/s is above the limit 0.25 m/s"), qPrintable(e));
        QVERIFY(!rig.tow({{0.2, 0, 0}, 2}, &e));
        QVERIFY2(e.contains("travels 0.400 m"), qPrintable(e));
        QVERIFY(!rig.tow({{0.1, 0, 0}, 0}, &e));
        QVERIFY2(e.contains("duration"), qPrintable(e));
    }
};

QTEST_APPLESS_MAIN(TestSimTargets)
#include "tst_sim_targets.moc"
