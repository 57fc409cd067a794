// The control laws on hand-computed sequences, the tuner's figures against independently
// computed values, the simulation's dead time, the feedforward inverse and the tracking runner.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "control/controller_spec.h"
#include "control/delay_line.h"
#include "control/feedforward.h"
#include "control/fopdt_simulation.h"
#include "control/force_reference.h"
#include "control/smith_predictor.h"
#include "control/thrust_estimator.h"
#include "control/tracking_runner.h"
#include "control/tuning.h"
#include "control/tuning_responses.h"
#include "rig/sim/sim_rig.h"

using namespace finlab;

namespace {
const FopdtPlant kPaper{0.00912, 0.34, 0.28};  // PAPER-TARGETS item 10
constexpr double kPi = std::numbers::pi;

// |1 + L| minimum by brute force on a uniform grid: no refinement, no log spacing.
double bruteForceMs(const FopdtPlant& m, const PidGains& g, double Tf)
{
    double ms = 0;
    for (double w = 1e-3; w < 200.0; w += 1e-3) {
        const std::complex<double> s(0, w);
        const auto C = g.Kp + g.Ki / s + g.Kd * s / (Tf * s + 1.0);
        const auto P = m.K * std::exp(-s * m.L_s) / (m.tau_s * s + 1.0);
        ms = std::max(ms, 1.0 / std::abs(1.0 + C * P));
    }
    return ms;
}

void writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

StaticModel staticModel(double intercept, const std::vector<std::pair<QString, double>>& terms)
{
    StaticModel m;
    m.target = "forward_cycle_N";
    m.intercept = intercept;
    for (const auto& [name, c] : terms) {
        RegressorTerm t;
        QString e;
        if (!parseRegressorTerm(name, &t, &e))
            qFatal("%s", qPrintable(e));
        m.terms.push_back(t);
        m.coefficients.push_back(c);
    }
    return m;
}
}  // namespace

class TestControl : public QObject {
    Q_OBJECT
private slots:
    void proportionalWithSetpointWeight()
    {
        PidSettings s;
        s.gains = {2.0, 0.0, 0.0};
        s.setpoint_weight_b = 0.5;
        s.u_max = 100;
        PidController c(s);
        // u = Kp (b r - y) = 2 (0.5 * 4 - y)
        QCOMPARE(c.update(4.0, 0.0, 0.1).u, 4.0);
        QCOMPARE(c.update(4.0, 1.0, 0.1).u, 2.0);
        QCOMPARE(c.update(4.0, 3.0, 0.1).u, 0.0);  // 2 (2 - 3) = -2, bounded at 0
        QVERIFY(c.update(4.0, 3.0, 0.1).saturated);
    }

    void integralIsForwardEuler()
    {
        PidSettings s;
        s.gains = {2.0, 1.0, 0.0};
        s.u_max = 100;
        PidController c(s);
        // r = 1, y = 0, h = 0.1: u_k = 2 + 0.1 k (the integral is updated after the output).
        const double expected[] = {2.0, 2.0, 2.1, 2.2, 2.3};  // the first step has no elapsed time
        for (double e : expected)
            QVERIFY(std::abs(c.update(1.0, 0.0, 0.1).u - e) < 1e-12);
        // y = 0.5: e = 0.5, P = 1; I was 0.4 after the last step -> u = 1.4, then 1.45.
        QVERIFY(std::abs(c.update(1.0, 0.5, 0.1).u - 1.4) < 1e-12);
        QVERIFY(std::abs(c.update(1.0, 0.5, 0.1).u - 1.45) < 1e-12);
    }

    void derivativeIsFilteredBackwardDifference()
    {
        PidSettings s;
        s.gains = {0.0, 0.0, 1.0};
        s.Tf_s = 0.1;
        s.u_min = -100;
        s.u_max = 100;
        PidController c(s);
        // D_k = (Tf D_{k-1} + Kd (y_{k-1} - y_k)) / (Tf + h), c = 0, h = 0.1
        QCOMPARE(c.update(0.0, 0.0, 0.1).u, 0.0);
        QVERIFY(std::abs(c.update(0.0, 1.0, 0.1).u - (-5.0)) < 1e-12);
        QVERIFY(std::abs(c.update(0.0, 1.0, 0.1).u - (-2.5)) < 1e-12);
        QVERIFY(std::abs(c.update(0.0, 1.0, 0.1).u - (-1.25)) < 1e-12);
        // With c = 0 a setpoint step gives no derivative kick; with c = 1 it does.
        PidController nokick(s);
        nokick.update(0.0, 0.0, 0.1);
        QCOMPARE(nokick.update(1.0, 0.0, 0.1).u, 0.0);
        s.setpoint_weight_c = 1.0;
        PidController kick(s);
        kick.update(0.0, 0.0, 0.1);
        QVERIFY(std::abs(kick.update(1.0, 0.0, 0.1).u - 5.0) < 1e-12);
        // N instead of Tf: Tf = Kd / (Kp N)
        PidSettings n;
        n.gains = {2.0, 0.0, 1.0};
        n.N = 5.0;
        QCOMPARE(n.filterTime(), 0.1);
    }

    void backCalculationBoundsTheIntegrator()
    {
        PidSettings s;
        s.gains = {1.0, 1.0, 0.0};
        s.u_max = 1.0;
        s.Tt_s = 1.0;
        PidController c(s);
        // r = 5 out of reach: I' = Ki e + (u - v) / Tt settles where 5 + (1 - 5 - I) = 0, I = 1.
        c.update(5.0, 0.0, 0.1);  // the first step has no elapsed time: nothing integrated
        QCOMPARE(c.integral(), 0.0);
        c.update(5.0, 0.0, 0.1);
        QVERIFY(std::abs(c.integral() - (0.5 + 0.1 * (1.0 - 5.0))) < 1e-12);  // first correction by hand
        for (int i = 0; i < 2000; ++i)
            QCOMPARE(c.update(5.0, 0.0, 0.1).u, 1.0);
        QVERIFY(std::abs(c.integral() - 1.0) < 1e-6);
        // Without anti-windup it would be 200 by now. When the error reverses the output leaves the
        // bound at once: v = Kp (r - y) + I = (0.2 - 0.5) + 1 = 0.7.
        const PidOutput back = c.update(0.2, 0.5, 0.1);
        QVERIFY(!back.saturated);
        QVERIFY(std::abs(back.u - 0.7) < 1e-6);
    }

    void clampingStopsIntegratingOutward()
    {
        PidSettings s;
        s.gains = {1.0, 1.0, 0.0};
        s.u_max = 1.0;
        s.anti_windup = AntiWindup::Clamping;
        PidController c(s);
        for (int i = 0; i < 100; ++i)
            c.update(5.0, 0.0, 0.1);
        QCOMPARE(c.integral(), 0.0);
        // An error back inside integrates again: r = 0.5, y = 0 -> v = 0.5 < 1, I grows by 0.05.
        c.update(0.5, 0.0, 0.1);
        QVERIFY(std::abs(c.integral() - 0.05) < 1e-12);
        // And the lower bound: a negative error while at 0 does not wind down.
        PidController d(s);
        for (int i = 0; i < 100; ++i)
            QCOMPARE(d.update(0.0, 3.0, 0.1).u, 0.0);
        QCOMPARE(d.integral(), 0.0);
    }

    void bumplessStartContinuesTheCurrentAmplitude()
    {
        PidSettings s;
        s.gains = {50.0, 100.0, 0.0};
        s.u_max = 60;
        PidController c(s);
        c.start(30.0, 0.4, 0.3, 12.0);  // tail at 30 deg, feedforward 12 deg
        const PidOutput first = c.update(0.4, 0.3, 0.01, 12.0);
        QVERIFY(std::abs(first.u - 30.0) < 1e-12);
        QVERIFY(std::abs(first.fb - 18.0) < 1e-12);
        // A P controller has no state: it starts from its law.
        PidSettings p;
        p.gains = {50.0, 0.0, 0.0};
        PidController pc(p);
        pc.start(30.0, 0.4, 0.3);
        QVERIFY(std::abs(pc.update(0.4, 0.3, 0.01).u - 5.0) < 1e-12);
    }

    void gainsAreChecked()
    {
        QVERIFY((PidGains{1, 2, 3}.check().isEmpty()));
        QVERIFY((PidGains{-1, 0, 0}.check().contains("Kp = -1")));
        QVERIFY((PidGains{1, NAN, 0}.check().contains("Ki")));
        QVERIFY((PidGains{1, 0, INFINITY}.check().contains("Kd")));
    }

    void fopdtReaderRefusesOtherFiles()
    {
        QTemporaryDir dir;
        const QString good = dir.filePath("good.json");
        writeFile(good, R"({"kind":"fopdt","K":0.00912,"tau_s":0.34,"L_s":0.28,"fit_percent":93.1,"K_se":1e-4,"tau_se":0.01,"L_se":0.01})");
        FopdtPlant m;
        QString e;
        QVERIFY2(FopdtPlant::readJson(good, &m, &e), qPrintable(e));
        QCOMPARE(m.K, 0.00912);
        QCOMPARE(m.L_s, 0.28);
        QCOMPARE(m.fit_percent, 93.1);
        const struct { QByteArray text; QString says; } bad[] = {
            {R"({"kind":"static","terms":["1","a"],"coefficients":{"1":0,"a":0.01}})", "\"kind\" is 'static'"},
            {R"({"K":0.01,"tau_s":0.3,"L_s":0.2})", "\"kind\" is 'missing'"},
            {R"({"kind":"fopdt","tau_s":0.3,"L_s":0.2})", "\"K\""},
            {R"({"kind":"fopdt","K":"nan","tau_s":0.3,"L_s":0.2})", "\"K\""},
            {R"({"kind":"fopdt","K":0.01,"tau_s":null,"L_s":0.2})", "\"tau_s\""},
            {R"({"kind":"fopdt","K":0.01,"tau_s":0.3})", "\"L_s\""},
            {R"({"kind":"fopdt","K":0.01,"tau_s":-0.3,"L_s":0.2})", "tau_s = -0.3"},
            {R"({"kind":"fopdt","K":0.01,"tau_s":1e300,"L_s":0.2})", "tau_s = 1e+300 s must be greater than 0 and at most 3600 s"},
            {R"({"kind":"fopdt","K":0.01,"tau_s":0.3,"L_s":7200})", "L_s = 7200 s must be between 0 and 3600 s"},
            {"not json", "not a JSON object (illegal value at offset"},
            {"", "the file is empty"},
            {" \n", "the file is empty"},
            {"[1, 2]", "not a JSON object (it holds an array)"},
        };
        for (const auto& b : bad) {
            const QString path = dir.filePath("bad.json");
            writeFile(path, b.text);
            QVERIFY(!FopdtPlant::readJson(path, &m, &e));
            QVERIFY2(e.contains(path) && e.contains(b.says), qPrintable(e));
        }
    }

    void simcPiAgainstClosedForms()
    {
        TuningResult r;
        QString e;
        QVERIFY2(tune(kPaper, TuningRule::Simc, ControllerType::PI, {}, &r, &e), qPrintable(e));
        const double K = kPaper.K, tau = kPaper.tau_s, L = kPaper.L_s;
        // Skogestad: Kc = tau / (K (tau_c + L)), Ti = min(tau, 4 (tau_c + L)), tau_c = L.
        QVERIFY(std::abs(r.gains.Kp - tau / (K * 2 * L)) < 1e-9);
        QVERIFY(std::abs(r.gains.Ti() - tau) < 1e-12);
        // Ti = tau cancels the plant pole: L(s) = Kp K e^{-Ls} / (tau s), so wc = Kp K / tau,
        // PM = 90° - wc L, and the phase crossover is at wL = π/2 with GM = (π / 2L) / wc.
        const double wc = r.gains.Kp * K / tau;
        QVERIFY(std::abs(r.figures.crossover_rad_s - wc) < 1e-6);
        QVERIFY(std::abs(r.figures.phase_margin_deg - (90.0 - wc * L * 180.0 / kPi)) < 1e-6);
        QVERIFY(std::abs(r.figures.gain_margin - kPi / (2 * L) / wc) < 1e-6);
        QVERIFY(std::abs(r.figures.Ms - bruteForceMs(kPaper, r.gains, 0.0)) < 2e-3);
        // PAPER-TARGETS item 13
        QVERIFY(std::abs(r.gains.Kp - 66.6) < 0.1);
        QVERIFY(std::abs(r.gains.Ki - 196) < 1.0);
        QVERIFY(std::abs(r.figures.phase_margin_deg - 61) < 1.0);
        QVERIFY(std::abs(r.figures.gain_margin - 3.1) < 0.1);
        QVERIFY(std::abs(r.figures.Ms - 1.6) < 0.05);
        QVERIFY(r.figures.stable);
    }

    // A dead time that is nearly zero passes the model's check; the rules would divide by it.
    void aVanishingDeadTimeGivesNoGains()
    {
        FopdtPlant tiny = kPaper;
        tiny.L_s = 1e-300;
        for (TuningRule rule : {TuningRule::Simc, TuningRule::Amigo, TuningRule::ZieglerNicholsStep}) {
            TuningResult r;
            QString e;
            QVERIFY(!tune(tiny, rule, ControllerType::PI, {}, &r, &e));
            QVERIFY2(e.contains("rule gives no usable gains for K = 0.00912, tau = 0.34 s, L = 1e-300 s (Ki = inf"),
                     qPrintable(e));
        }
        // The Smith predictor's gains go through the same check: with K = 1e-310 they overflow.
        FopdtPlant faint = kPaper;
        faint.K = 1e-310;
        QVERIFY2(tunedGainsProblem("smith-imc", faint, smithGains(faint, ControllerType::PI, -1.0))
                     .contains("the smith-imc rule gives no usable gains for K = 1e-310"),
                 qPrintable(tunedGainsProblem("smith-imc", faint, smithGains(faint, ControllerType::PI, -1.0))));
        QVERIFY(tunedGainsProblem("smith-imc", kPaper, smithGains(kPaper, ControllerType::PI, -1.0)).isEmpty());
        // A short but real dead time still tunes.
        tiny.L_s = 0.01;
        TuningResult r;
        QString e;
        QVERIFY2(tune(tiny, TuningRule::Simc, ControllerType::PI, {}, &r, &e), qPrintable(e));
        QVERIFY(std::isfinite(r.gains.Ki) && r.gains.Ki > 0.0);
    }

    void amigoAndUltimatePoint()
    {
        TuningResult r;
        QString e;
        QVERIFY(tune(kPaper, TuningRule::Amigo, ControllerType::PI, {}, &r, &e));
        QVERIFY(std::abs(r.gains.Kp - 30.1) < 0.1);
        QVERIFY(std::abs(r.gains.Ti() - 0.33) < 0.005);
        // The ultimate point by a plain scan of the plant's phase on a uniform grid.
        double w180 = 0;
        for (double w = 1e-4;; w += 1e-5)
            if (std::atan(w * kPaper.tau_s) + w * kPaper.L_s >= kPi) {
                w180 = w;
                break;
            }
        const double Ku = std::sqrt(1 + std::pow(w180 * kPaper.tau_s, 2)) / kPaper.K;
        QVERIFY(std::abs(r.ultimate.Ku - Ku) < 0.01);
        QVERIFY(std::abs(r.ultimate.Pu_s - 2 * kPi / w180) < 1e-4);
        QVERIFY(std::abs(r.ultimate.Ku - 284) < 1.0);
        QVERIFY(std::abs(r.ultimate.Pu_s - 0.89) < 0.01);
        // A P controller at Ku sits on the limit: GM = 1.
        const LoopFigures at = analyseLoop(kPaper, {r.ultimate.Ku, 0, 0}, 0);
        QVERIFY(std::abs(at.gain_margin - 1.0) < 1e-6);
        // ZN ultimate PI is 0.45 Ku, Pu / 1.2.
        QVERIFY(tune(kPaper, TuningRule::ZieglerNicholsUltimate, ControllerType::PI, {}, &r, &e));
        QVERIFY(std::abs(r.gains.Kp - 0.45 * Ku) < 0.01);
        QVERIFY(!tune(kPaper, TuningRule::Amigo, ControllerType::P, {}, &r, &e));
    }

    void marginsOfAPidAgainstBruteForce()
    {
        // Ziegler-Nichols step PID (with a derivative filter), checked on a uniform grid.
        TuningResult r;
        QString e;
        QVERIFY(tune(kPaper, TuningRule::ZieglerNicholsStep, ControllerType::PID, {}, &r, &e));
        const double a = kPaper.K * kPaper.L_s / kPaper.tau_s;
        QVERIFY(std::abs(r.gains.Kp - 1.2 / a) < 1e-9);
        double pm = 1e9, gm = 1e9, prev_mag = 0, prev_ph = 0;
        for (double w = 1e-3; w < 300; w += 1e-3) {
            const auto L = controllerResponse(r.gains, r.Tf_s, w) * plantResponse(kPaper, w);
            const double mag = std::abs(L);
            const double ph = loopPhase(kPaper, r.gains, r.Tf_s, w);
            if (w > 1e-3 && (mag - 1) * (prev_mag - 1) <= 0)
                pm = std::min(pm, 180 + ph * 180 / kPi);
            if (w > 1e-3 && (ph + kPi) * (prev_ph + kPi) <= 0)
                gm = std::min(gm, 1 / mag);
            prev_mag = mag;
            prev_ph = ph;
        }
        QVERIFY2(std::abs(r.figures.phase_margin_deg - pm) < 0.05, qPrintable(QString::number(pm)));
        QVERIFY2(std::abs(r.figures.gain_margin - gm) < 1e-3, qPrintable(QString::number(gm)));
        QVERIFY(std::abs(r.figures.Ms - bruteForceMs(kPaper, r.gains, r.Tf_s)) < 5e-3);
    }

    void phaseMarginDesignMeetsItsTarget()
    {
        for (ControllerType type : {ControllerType::P, ControllerType::PI, ControllerType::PID}) {
            for (double target : {45.0, 60.0}) {
                TuningOptions o;
                o.phase_margin_deg = target;
                TuningResult r;
                QString e;
                QVERIFY2(tune(kPaper, TuningRule::PhaseMargin, type, o, &r, &e), qPrintable(e));
                QVERIFY(r.figures.stable);
                QVERIFY(r.figures.phase_margin_deg >= target - 1e-6);
                QVERIFY(r.figures.gain_margin >= o.min_gain_margin - 1e-6);
                // The highest crossover: one of the two constraints is active.
                QVERIFY(std::abs(r.figures.phase_margin_deg - target) < 0.01
                        || std::abs(r.figures.gain_margin - o.min_gain_margin) < 1e-3);
                // |L(j wc)| = 1 at the reported crossover.
                const double wc = r.figures.crossover_rad_s;
                QVERIFY(std::abs(std::abs(controllerResponse(r.gains, r.Tf_s, wc) * plantResponse(kPaper, wc)) - 1) < 1e-6);
            }
        }
        TuningResult pi;
        QString e;
        QVERIFY(tune(kPaper, TuningRule::PhaseMargin, ControllerType::PI, {}, &pi, &e));
        QVERIFY(std::abs(pi.figures.phase_margin_deg - 60) < 0.01);
        // Faster than SIMC's crossover at the same margin.
        TuningResult simc;
        QVERIFY(tune(kPaper, TuningRule::Simc, ControllerType::PI, {}, &simc, &e));
        QVERIFY(pi.figures.crossover_rad_s > simc.figures.crossover_rad_s);
    }

    void otherRulesFollowTheirFormulas()
    {
        const double K = kPaper.K, tau = kPaper.tau_s, L = kPaper.L_s;
        TuningResult r;
        QString e;
        TuningOptions o;
        o.lambda_s = 0.5;
        QVERIFY(tune(kPaper, TuningRule::Imc, ControllerType::PI, o, &r, &e));
        QVERIFY(std::abs(r.gains.Kp - tau / (K * (0.5 + L))) < 1e-9);
        QVERIFY(std::abs(r.gains.Ti() - tau) < 1e-12);
        QVERIFY(tune(kPaper, TuningRule::CohenCoon, ControllerType::PI, {}, &r, &e));
        QVERIFY(std::abs(r.gains.Kp - tau / (K * L) * (0.9 + L / (12 * tau))) < 1e-9);
        QVERIFY(std::abs(r.gains.Ti() - L * (30 + 3 * L / tau) / (9 + 20 * L / tau)) < 1e-12);
        QVERIFY(tune(kPaper, TuningRule::ZieglerNicholsStep, ControllerType::PI, {}, &r, &e));
        QVERIFY(std::abs(r.gains.Ti() - 3 * L) < 1e-12);
        // A negative-gain plant is refused, with the reason.
        QVERIFY(!tune({-0.866, 0.13, 0.12}, TuningRule::Simc, ControllerType::PI, {}, &r, &e));
        QVERIFY(e.contains("negative"));
    }

    void delayLineInterpolates()
    {
        DelayLine d(0.25, 7.0);
        QCOMPARE(d.delayedAt(0.0), 7.0);
        for (int k = 0; k <= 100; ++k)
            d.push(k * 0.1, k * 0.1 * 2.0);  // v = 2 t
        QVERIFY(std::abs(d.delayedAt(5.0) - 2 * 4.75) < 1e-12);  // between samples 4.7 and 4.8
        QVERIFY(std::abs(d.delayedAt(5.33) - 2 * 5.08) < 1e-12);
    }

    void simulationHasTheExactDeadTime()
    {
        // P control, no saturation: nothing moves before L; steady state Kp K / (1 + Kp K) r.
        PidSettings s;
        s.gains = {50.0, 0.0, 0.0};
        s.u_max = 1e9;
        const auto sim = simulateClosedLoop(kPaper, s, [](double) { return 0.3; }, 6.0);
        for (std::size_t i = 0; sim.t_s[i] < kPaper.L_s - 1e-9; ++i)
            QCOMPARE(sim.output[i], 0.0);
        const std::size_t just_after = static_cast<std::size_t>(std::llround((kPaper.L_s + 0.01) / 1e-3));
        QVERIFY(sim.output[just_after] > 0.0);
        // Open loop until 2L: y = K u0 (1 - exp(-(t - L) / tau)) with u0 = Kp r.
        const double t = 0.5;
        const std::size_t k = static_cast<std::size_t>(std::llround(t / 1e-3));
        const double open = kPaper.K * 50 * 0.3 * (1 - std::exp(-(t - kPaper.L_s) / kPaper.tau_s));
        QVERIFY2(std::abs(sim.output[k] - open) < 2e-3 * open, qPrintable(QString::number(sim.output[k] / open)));
        const double kk = 50 * kPaper.K;
        QVERIFY(std::abs(sim.output.back() - kk / (1 + kk) * 0.3) < 1e-4);
    }

    void simulatedIntegratorStaysBoundedUnderSaturation()
    {
        // A reference above the reach (K * 60 = 0.547 N) for 10 s, then back inside.
        PidSettings s;
        s.gains = {66.6, 196.0, 0.0};
        s.u_max = 60.0;
        auto ref = [](double t) { return t < 10.0 ? 0.8 : 0.3; };
        const auto aw = simulateClosedLoop(kPaper, s, ref, 16.0);
        s.Tt_s = 1e9;  // back-calculation switched off in effect
        const auto wound = simulateClosedLoop(kPaper, s, ref, 16.0);
        for (double u : aw.command)
            QVERIFY(u >= 0.0 && u <= 60.0);
        QVERIFY(aw.saturated_s > 9.0);
        // 1 s after the reference drops, the anti-windup loop is close to 0.3 N; the wound one is
        // still pinned at the bound by its integrator.
        const std::size_t k = static_cast<std::size_t>(std::llround(12.0 / 1e-3));
        QVERIFY2(std::abs(aw.output[k] - 0.3) < 0.03, qPrintable(QString::number(aw.output[k])));
        QVERIFY(wound.command[k] == 60.0);
        QVERIFY(std::abs(aw.output.back() - 0.3) < 0.005);
    }

    void staticModelFeedforwardInverts()
    {
        RigLimits limits;
        // -0.1 + 0.01 a + 0.002 b = 0.3 at b = 0: a = 40; at b = 10: a = 38. da drops out at steady state.
        StaticModelFeedforward ff(staticModel(-0.1, {{"a", 0.01}, {"b", 0.002}, {"da", 5.0}}), limits);
        QVERIFY(std::abs(ff.amplitudeFor(0.3, 0, 1.4) - 40.0) < 1e-9);
        QVERIFY(std::abs(ff.amplitudeFor(0.3, 10, 1.4) - 38.0) < 1e-9);
        QVERIFY(std::abs(ff.maxForce(0, 1.4) - 0.5) < 1e-12);   // a <= 60
        QVERIFY(std::abs(ff.maxForce(10, 1.4) - 0.42) < 1e-12); // a <= 50 at |b| = 10
        double a;
        QString e;
        QVERIFY(!ff.invert(0.6, 0, 1.4, &a, &e));
        QVERIFY2(e.contains("out of reach"), qPrintable(e));
        QCOMPARE(a, 60.0);                       // beyond reach: the bound
        QCOMPARE(ff.amplitudeFor(-1.0, 0, 1.4), 0.0);
        // A cubic with an a*b cross term: the inverse reproduces the force.
        const StaticModel cubic = staticModel(-0.193, {{"a", 0.0227}, {"a2", -3.07e-4}, {"a3", 2.27e-6}, {"a*b", 1e-4}});
        StaticModelFeedforward inv(cubic, limits);
        for (double f : {0.15, 0.3, 0.45})
            QVERIFY(std::abs(cubic.steadyState(inv.amplitudeFor(f, 5, 1.4), 5) - f) < 1e-9);
        // The file format, and a file of another kind.
        QTemporaryDir dir;
        writeFile(dir.filePath("s.json"), R"({"kind":"static","terms":["a","a2"],"coefficients":{"1":-0.1,"a":0.01,"a2":0.0}})");
        auto loaded = StaticModelFeedforward::load(dir.filePath("s.json"), limits, &e);
        QVERIFY2(loaded, qPrintable(e));
        QVERIFY(std::abs(loaded->amplitudeFor(0.3, 0, 1.4) - 40.0) < 1e-9);
        writeFile(dir.filePath("f.json"), R"({"kind":"fopdt","K":0.01,"tau_s":0.3,"L_s":0.2})");
        QVERIFY(!StaticModelFeedforward::load(dir.filePath("f.json"), limits, &e));
        QVERIFY2(e.contains("f.json") && e.contains("'fopdt'"), qPrintable(e));
    }

    void smithPredictorRemovesTheDelayOnAnExactModel()
    {
        // Plant = model: y(t) + ŷ(t) - ŷ(t - L) must equal the delay-free model output.
        SmithPredictor sp(kPaper);
        DelayLine plant_delay(kPaper.L_s, 0.0);
        double y = 0, free = 0;
        const double h = 0.01, a = 1 - std::exp(-h / kPaper.tau_s);
        sp.start(0.0, 0.0);
        for (int k = 1; k <= 300; ++k) {
            const double t = k * h;
            const double u = t < 1.0 ? 20.0 : 35.0;
            // Both advance over [t - h, t] with the command set at t - h.
            const double corr = sp.advance(t);
            QVERIFY2(std::abs(y + corr - free) < 1e-9, qPrintable(QString::number(t)));
            sp.setCommand(u);
            plant_delay.push(t, u);
            y += a * (kPaper.K * plant_delay.delayedAt(t) - y);  // the command set at t - L, held over h
            free += a * (kPaper.K * u - free);
        }
    }

    // The loop a Smith predictor closes, C G / (1 + C (M0 - M)), written out here and scanned on a
    // uniform grid with its phase unwrapped step by step: the exact model with IMC gains
    // (e^(-Ls) / (λs + 1 - e^(-Ls)) in closed form), and a model that is off in K and L.
    void smithLoopMarginsAgainstBruteForce()
    {
        const PidGains imc = smithGains(kPaper, ControllerType::PI, -1.0);
        QVERIFY(std::abs(imc.Kp - kPaper.tau_s / (kPaper.K * kPaper.L_s)) < 1e-9);
        QVERIFY(std::abs(imc.Ki - imc.Kp / kPaper.tau_s) < 1e-9);
        const FopdtPlant off{1.2 * kPaper.K, kPaper.tau_s, 0.2};
        for (const FopdtPlant& model : {kPaper, off}) {
            auto loop = [&](double w) {
                const std::complex<double> s(0, w);
                const auto C = imc.Kp + imc.Ki / s;
                const auto G = kPaper.K * std::exp(-s * kPaper.L_s) / (kPaper.tau_s * s + 1.0);
                const auto M0 = model.K / (model.tau_s * s + 1.0);
                return C * G / (1.0 + C * (M0 - M0 * std::exp(-s * model.L_s)));
            };
            double pm = 1e9, gm = 1e9, ms = 0, prev_mag = 0, ph = 0, prev_ph = 0;
            std::complex<double> prev_L;
            for (double w = 1e-3; w < 300; w += 1e-3) {
                const auto L = loop(w);
                const double mag = std::abs(L);
                ph = w == 1e-3 ? std::arg(L) : ph + std::arg(L / prev_L);
                if (w > 1e-3 && (mag - 1) * (prev_mag - 1) <= 0)
                    pm = std::min(pm, 180 + ph * 180 / kPi);
                for (int k = 0; k < 4; ++k)
                    if (w > 1e-3 && (ph + kPi + 2 * k * kPi) * (prev_ph + kPi + 2 * k * kPi) <= 0)
                        gm = std::min(gm, 1 / mag);
                ms = std::max(ms, 1.0 / std::abs(1.0 + L));
                prev_mag = mag;
                prev_ph = ph;
                prev_L = L;
            }
            const LoopFigures f = analyseLoop(kPaper, imc, 0.0, 20000, model);
            QVERIFY2(std::abs(f.phase_margin_deg - pm) < 0.05, qPrintable(QString("%1 vs %2").arg(f.phase_margin_deg).arg(pm)));
            QVERIFY2(std::abs(f.gain_margin - gm) < 2e-3, qPrintable(QString("%1 vs %2").arg(f.gain_margin).arg(gm)));
            QVERIFY2(std::abs(f.Ms - ms) < 5e-3, qPrintable(QString("%1 vs %2").arg(f.Ms).arg(ms)));
            QVERIFY(f.stable);
            qInfo("Smith, model K %.5f L %.2f: PM %.2f deg, GM %.3f, Ms %.3f", model.K, model.L_s, f.phase_margin_deg,
                  f.gain_margin, f.Ms);
        }
        // The same gains without the predictor see the whole delay: L = e^(-Ls) / (λs) crosses
        // over at 1/λ with a phase margin of 90° - L/λ rad, 32.7° against 68.2° with it.
        const double plain_pm = analyseLoop(kPaper, imc, 0.0).phase_margin_deg;
        const double lambda = kPaper.L_s;  // smithGains default
        QVERIFY2(std::abs(plain_pm - (90.0 - kPaper.L_s / lambda * 180.0 / kPi)) < 0.01, qPrintable(QString::number(plain_pm)));
        QVERIFY(analyseLoop(kPaper, imc, 0.0, 20000, kPaper).phase_margin_deg > plain_pm + 30.0);
    }

    // On the exact model the predictor leaves e^(-Ls) / (λs + 1): the step response is the
    // delayed first-order lag, so its rise and settling times are known in closed form.
    void smithResponseIsTheDelayedLag()
    {
        PidSettings settings;
        settings.gains = smithGains(kPaper, ControllerType::PI, -1.0);
        const TuningResponses r = simulateTuningResponses(kPaper, settings, 60.0, 20.0, false, true);
        const double lambda = kPaper.L_s;
        QVERIFY(r.step_metrics.overshoot_percent < 1e-3);
        QVERIFY2(std::abs(r.step_metrics.rise_time_s - lambda * std::log(9.0)) < 0.003,
                 qPrintable(QString::number(r.step_metrics.rise_time_s)));
        QVERIFY2(std::abs(r.step_metrics.settling_time_s - (kPaper.L_s + lambda * std::log(50.0))) < 0.003,
                 qPrintable(QString::number(r.step_metrics.settling_time_s)));
        // Nothing moves before the delay has passed, and the force then follows 1 - e^(-(t - L)/λ).
        for (std::size_t i = 0; i < r.step.t_s.size(); i += 50) {
            const double since = r.step.t_s[i] - r.step_at_s - kPaper.L_s;
            const double expected = since <= 0 ? 0.0 : r.step_to_N * (1 - std::exp(-since / lambda));
            QVERIFY2(std::abs(r.step.output[i] - expected) < 2e-3 * r.step_to_N,
                     qPrintable(QString("t %1: %2 vs %3").arg(r.step.t_s[i]).arg(r.step.output[i]).arg(expected)));
        }
        // Without the predictor, the step settles later (counted from the step too).
        TuningResult simc;
        QString e;
        QVERIFY(tune(kPaper, TuningRule::Simc, ControllerType::PI, {}, &simc, &e));
        settings.gains = simc.gains;
        const TuningResponses plain = simulateTuningResponses(kPaper, settings);
        QVERIFY(plain.step_metrics.settling_time_s > r.step_metrics.settling_time_s);
        QVERIFY(plain.step_metrics.settling_time_s < 2.0);
    }

    void referencesFollowTheirDefinitions()
    {
        ForceReference r;
        QString e;
        QVERIFY(ForceReference::parse("half-sine:min=0.2,max=0.45,period=10", &r, &e));
        QCOMPARE(r.at(0), 0.2);
        QVERIFY(std::abs(r.at(5) - 0.45) < 1e-12);
        QVERIFY(std::abs(r.at(12.5) - (0.2 + 0.25 * std::sin(kPi / 4))) < 1e-12);
        QCOMPARE(r.firstCycleEnd(), 10.0);
        QVERIFY(std::abs(r.maxOver(20) - 0.45) < 1e-9);
        QVERIFY(ForceReference::parse("step:to=0.4,from=0.1,at=2", &r, &e));
        QCOMPARE(r.at(1.99), 0.1);
        QCOMPARE(r.at(2.0), 0.4);
        QVERIFY(ForceReference::parse("ramp:from=0.1,to=0.5,duration=4,at=1", &r, &e));
        QCOMPARE(r.at(0.5), 0.1);
        QVERIFY(std::abs(r.at(3.0) - 0.3) < 1e-12);
        QCOMPARE(r.at(9.0), 0.5);
        QTemporaryDir dir;
        writeFile(dir.filePath("p.csv"), "t_s,reference_N\n0,0.1\n2,0.3\n4,0.2\n");
        QVERIFY2(ForceReference::parse("csv:" + dir.filePath("p.csv"), &r, &e), qPrintable(e));
        QVERIFY(std::abs(r.at(1.0) - 0.2) < 1e-12);
        QVERIFY(std::abs(r.at(3.0) - 0.25) < 1e-12);
        QCOMPARE(r.at(10.0), 0.2);
        writeFile(dir.filePath("bad.csv"), "t_s,reference_N\n0,0.1\n0,0.3\n");
        QVERIFY(!ForceReference::parse("csv:" + dir.filePath("bad.csv"), &r, &e));
        QVERIFY(e.contains("bad.csv:3"));
        QVERIFY(!ForceReference::parse("half-sine:min=0.2,max=0.4", &r, &e));
        QVERIFY(e.contains("period"));
        QVERIFY(!ForceReference::parse("square:a=1", &r, &e));
        QVERIFY(!ForceReference::parse("step:to=x", &r, &e));
        QVERIFY(e.contains("to = 'x'"));
    }

    void halfCycleEstimateHasHalfTheDelay()
    {
        // Forward force = a slow ramp (0.1 N/s) + a ripple at 2f, f = 1.4 Hz, 100 Hz samples. The
        // full-cycle mean lags the ramp by half a cycle (T/2), the half-cycle mean by T/4; both
        // remove the 2f ripple.
        const double f = 1.4, T = 1.0 / f;
        ThrustEstimator full(ThrustEstimate::FullCycle), half(ThrustEstimate::HalfCycle);
        double e_full = 0, e_half = 0;
        for (int k = 0; k <= 1000; ++k) {
            const double t = k * 0.01;
            const double x = 0.1 * t + 0.2 * std::sin(2 * kPi * 2 * f * t);
            ProcessedSample s;
            s.raw.t_s = t;
            s.raw.phase_cycles = f * t;
            s.forward_N = x;
            s.forward_cycle_N = NAN;
            const double h = half.add(s);
            if (t > 2.0) {
                e_half = std::max(e_half, std::abs(h - 0.1 * (t - T / 4)));
            }
        }
        // The full-cycle estimate is the pipeline's: check it through a CycleAverager of one cycle.
        CycleAverager one(1.0);
        for (int k = 0; k <= 1000; ++k) {
            const double t = k * 0.01;
            one.add(t, f * t, 0.1 * t + 0.2 * std::sin(2 * kPi * 2 * f * t));
            if (t > 2.0)
                e_full = std::max(e_full, std::abs(one.mean() - 0.1 * (t - T / 2)));
        }
        QVERIFY2(e_half < 0.005, qPrintable(QString::number(e_half)));  // trapezoids on a 100 Hz sine
        QVERIFY2(e_full < 0.005, qPrintable(QString::number(e_full)));
        QVERIFY(std::isnan(full.add(ProcessedSample{})));  // the full-cycle estimate is the sample's own field
    }

    void trackerOnTheSimulatedRig()
    {
        // Feedforward from the simulator's own static map (cubic over 20..60 deg) plus a PI, in
        // virtual time: bumpless from a flapping tail, bounded commands, small error.
        const StaticModel model = staticModel(-0.1930215, {{"a", 0.022689035}, {"a2", -0.00030696977}, {"a3", 2.2708591e-06}});
        QString e;
        SimRigConfig rc;
        rc.seed = 3;
        SimRig rig(rc);
        QVERIFY(rig.open(&e));
        AcquisitionPipeline pipeline;
        AcquisitionLoop loop(rig, pipeline);
        QVERIFY(loop.tare(1.0, &e));
        QVERIFY(rig.setWaveform({30.0, 0.0, 1.4}, &e));
        QVERIFY(loop.runUntil([](const ProcessedSample& s) { return s.raw.t_s > 4.0; }, &e));

        TrackingConfig c;
        QVERIFY(ForceReference::parse("half-sine:min=0.2,max=0.45,period=8", &c.reference, &e));
        c.pid.gains = {30.0, 60.0, 0.0};
        c.feedforward = std::make_shared<StaticModelFeedforward>(model, rig.limits());
        c.preview_s = 0.28;
        c.ff_lag_s = 0.34;
        c.duration_s = 24.0;
        c.limits = rig.limits();
        TrackingRunner runner(rig, c);
        loop.addConsumer(&runner);
        QVERIFY(loop.runUntil([&](const ProcessedSample&) { return runner.finished(); }, &e));
        runner.stop();
        QVERIFY(!runner.failed());
        const auto& rows = runner.rows();
        QCOMPARE(rows.size(), std::size_t(2401));
        // The cycle mean is valid at once (the tail was flapping): the PI starts bumpless at 30 deg.
        QVERIFY(std::isfinite(rows[0].forward_cycle_N));
        QVERIFY(std::abs(rows[0].a_deg - 30.0) < 1e-9);
        for (const TrackingRow& r : rows)
            QVERIFY(r.a_deg >= 0.0 && r.a_deg <= 60.0 + 1e-9);
        const TrackingMetrics m = runner.metrics();
        QVERIFY2(m.rmse_after_first_cycle_N < 0.03, qPrintable(QString::number(m.rmse_after_first_cycle_N)));
        QVERIFY(m.max_abs_error_N < 0.08);
        QCOMPARE(m.saturated_s, 0.0);
        QCOMPARE(rig.servoAngleDeg() == 0.0, false);  // still flapping until the caller centres
    }

    void trackerIntegratorBoundedOnTheRig()
    {
        // A reference beyond the reach: the command sits at the bound, and once the reference
        // drops the back-calculated integrator lets go within a few seconds.
        SimRig rig;
        QString e;
        QVERIFY(rig.open(&e));
        AcquisitionPipeline pipeline;
        AcquisitionLoop loop(rig, pipeline);
        QVERIFY(loop.tare(1.0, &e));
        TrackingConfig c;
        QVERIFY(ForceReference::parse("step:from=0.9,to=0.3,at=15", &c.reference, &e));
        c.pid.gains = {66.6, 196.0, 0.0};
        c.duration_s = 25.0;
        c.limits = rig.limits();
        TrackingRunner runner(rig, c);
        loop.addConsumer(&runner);
        QVERIFY(loop.runUntil([&](const ProcessedSample&) { return runner.finished(); }, &e));
        const auto& rows = runner.rows();
        const TrackingMetrics m = runner.metrics();
        QVERIFY2(m.saturated_s > 12.0, qPrintable(QString::number(m.saturated_s)));
        QCOMPARE(rows[1400].a_deg, 60.0);
        // 4 s after the drop the force is back near 0.3 N (the cycle mean's noise is about 0.016 N).
        double worst = 0, sq = 0;
        int n = 0;
        for (const TrackingRow& r : rows)
            if (r.t_s > 19.0) {
                worst = std::max(worst, std::abs(r.forward_cycle_N - 0.3));
                sq += std::pow(r.forward_cycle_N - 0.3, 2);
                ++n;
            }
        qInfo("after the drop: worst %.4f N, rms %.4f N", worst, std::sqrt(sq / n));
        QVERIFY2(std::sqrt(sq / n) < 0.03, qPrintable(QString::number(std::sqrt(sq / n))));
        QVERIFY2(worst < 0.09, qPrintable(QString::number(worst)));
        // The command left the bound within 1.5 s of the drop (a wound-up integrator would need ~10 s).
        QVERIFY(rows[1650].a_deg < 60.0);
        runner.stop();
    }
};

QTEST_GUILESS_MAIN(TestControl)
#include "tst_control.moc"
