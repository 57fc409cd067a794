// `finlab tune` and `finlab track` end to end: the real binary, its files, its refusals.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "io/csv_table.h"

using namespace finlab;

namespace {
struct Run {
    int code = -1;
    QString out, err;
};

Run runFinlab(const QStringList& args)
{
    QProcess p;
    p.start(FINLAB_BIN, args);
    if (!p.waitForFinished(120000))
        qFatal("finlab %s did not finish", qPrintable(args.join(' ')));
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

void writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

// The simulator's static map at 1.4 Hz, b = 0, as a cubic over 20..60 deg (fitted offline to
// TankModel::steadyForward; any reasonable static model would do for these tests).
const QByteArray kStatic =
    R"({"kind":"static","terms":["a","a2","a3"],"coefficients":{"1":-0.1930215,"a":0.022689035,"a2":-0.00030696977,"a3":2.2708591e-06}})";
const QByteArray kFopdt =
    R"({"kind":"fopdt","K":0.00912,"tau_s":0.34,"L_s":0.28,"fit_percent":92.0,"K_se":0.0001,"tau_se":0.01,"L_se":0.01})";
}  // namespace

class TestControlCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString fopdt_, static_;

private slots:
    void initTestCase()
    {
        fopdt_ = dir_.filePath("fopdt.json");
        static_ = dir_.filePath("static.json");
        writeFile(fopdt_, kFopdt);
        writeFile(static_, kStatic);
    }

    void tuneWritesGainsAndFigures()
    {
        const QString json = dir_.filePath("simc.json");
        const Run r = runFinlab({"tune", "--model", fopdt_, "--rule", "simc", "--type", "pi", "--json", json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = readJson(json);
        for (const char* key : {"Kp", "Ki", "Kd", "phase_margin_deg", "gain_margin", "Ms", "crossover_rad_s",
                                "ultimate_gain", "ultimate_period_s", "step_response", "half_sine_response"})
            QVERIFY2(o.contains(key), key);
        // Independent: Kp = tau / (K 2L), Ki = Kp / tau, PM = 90° - (Kp K / tau) L.
        const double Kp = 0.34 / (0.00912 * 0.56);
        QVERIFY(std::abs(o["Kp"].toDouble() - Kp) < 1e-6);
        QVERIFY(std::abs(o["Ki"].toDouble() - Kp / 0.34) < 1e-6);
        QCOMPARE(o["Kd"].toDouble(), 0.0);
        QVERIFY(std::abs(o["phase_margin_deg"].toDouble() - (90 - Kp * 0.00912 / 0.34 * 0.28 * 180 / M_PI)) < 1e-4);
        QVERIFY(r.out.contains("Kp 66.57 deg/N"));
        QVERIFY(r.out.contains("phase margin 61.35 deg"));
        // The simulated step settles on the reference with the integrator.
        const QJsonObject step = o["step_response"].toObject();
        QVERIFY(step["overshoot_percent"].toDouble() < 15.0);
        // Counted from the step at 1 s: 1.7 s on this model.
        QVERIFY2(std::abs(step["settling_time_s"].toDouble() - 1.7) < 0.05, qPrintable(QString::number(step["settling_time_s"].toDouble())));

        // With the Smith predictor on the model the gains are IMC on the delay-free model
        // (Kp = tau / (K lambda), Ti = tau, lambda = L), and the closed loop on the exact model is
        // e^(-L s) / (lambda s + 1): no overshoot, rise lambda ln 9, settling L + lambda ln 50.
        const Run smith = runFinlab({"tune", "--model", fopdt_, "--smith", "--json", json});
        QVERIFY2(smith.code == 0, qPrintable(smith.err));
        const QJsonObject so = readJson(json);
        QCOMPARE(so["rule"].toString(), QString("smith-imc"));
        QCOMPARE(so["smith"].toBool(), true);
        QVERIFY(std::abs(so["Kp"].toDouble() - 0.34 / (0.00912 * 0.28)) < 1e-6);
        QVERIFY(std::abs(so["Ki"].toDouble() - 1.0 / (0.00912 * 0.28)) < 1e-6);
        const QJsonObject sstep = so["step_response"].toObject();
        QVERIFY(sstep["overshoot_percent"].toDouble() < 1e-3);
        QVERIFY2(std::abs(sstep["rise_time_s"].toDouble() - 0.28 * std::log(9.0)) < 0.005, qPrintable(QString::number(sstep["rise_time_s"].toDouble())));
        QVERIFY2(std::abs(sstep["settling_time_s"].toDouble() - (0.28 + 0.28 * std::log(50.0))) < 0.005,
                 qPrintable(QString::number(sstep["settling_time_s"].toDouble())));
        QVERIFY(smith.out.startsWith("smith-imc pi on K 0.00912 N/deg"));
        QVERIFY(smith.out.contains("Smith predictor on the model"));
        // It tracks the half-sine better than SIMC without the predictor.
        QVERIFY(so["half_sine_response"].toObject()["rmse_N"].toDouble() < o["half_sine_response"].toObject()["rmse_N"].toDouble());
        // A rule's gains with the predictor: the same gains, the margins of the loop it closes.
        const Run simc_smith = runFinlab({"tune", "--model", fopdt_, "--rule", "simc", "--smith", "--json", json});
        QVERIFY2(simc_smith.code == 0, qPrintable(simc_smith.err));
        const QJsonObject ss = readJson(json);
        QCOMPARE(ss["rule"].toString(), QString("simc"));
        QCOMPARE(ss["Kp"].toDouble(), o["Kp"].toDouble());
        QVERIFY(ss["phase_margin_deg"].toDouble() > o["phase_margin_deg"].toDouble() + 10.0);

        for (const char* rule : {"imc", "amigo", "zn", "zn-ultimate", "cc", "pm"}) {
            const Run t = runFinlab({"tune", "--model", fopdt_, "--rule", rule, "--type", "pid", "--json", json});
            QVERIFY2(t.code == 0, qPrintable(QString(rule) + ": " + t.err));
            QVERIFY(readJson(json)["Kd"].toDouble() > 0.0);
        }
        const Run pm = runFinlab({"tune", "--model", fopdt_, "--rule", "pm", "--type", "pi", "--pm", "50", "--json", json});
        QCOMPARE(pm.code, 0);
        QVERIFY(std::abs(readJson(json)["phase_margin_deg"].toDouble() - 50.0) < 0.01);
    }

    void tuneRefusesWithExitTwo()
    {
        const QString json = dir_.filePath("x.json");
        struct Case { QStringList args; QString says; };
        const QList<Case> cases = {
            {{"tune", "--model", static_, "--json", json}, "\"kind\" is 'static'"},
            {{"tune", "--model", dir_.filePath("missing.json"), "--json", json}, "missing.json"},
            {{"tune", "--model", fopdt_, "--rule", "magic"}, "--rule"},
            {{"tune", "--model", fopdt_, "--type", "pd"}, "--type"},
            {{"tune", "--model", fopdt_, "--rule", "amigo", "--type", "p"}, "AMIGO has no P rule"},
            {{"tune", "--model", fopdt_, "--rule", "pm", "--pm", "120"}, "--pm"},
            {{"tune", "--model", fopdt_, "--smith", "--lambda", "0"}, "--lambda"},
            {{"tune"}, "--model"},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + " -> " + QString::number(r.code)));
            QVERIFY2(r.err.contains(c.says), qPrintable(r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QVERIFY(!QFile::exists(json));
    }

    void trackWritesTheRunAndItsMetrics()
    {
        const QString out = dir_.filePath("ffpi");
        const Run r = runFinlab({"track", "--rig", "sim", "--controller", "paper-ff-pi", "--model", static_, "--reference",
                                 "half-sine:min=0.2,max=0.45,period=10", "--duration", "30", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(out + "/track.csv", &t, &e), qPrintable(e));
        for (const char* c : {"t_s", "reference_N", "forward_cycle_N", "a_deg", "ff_deg", "fb_deg", "b_deg", "f_Hz"})
            QVERIFY2(t.column(c) >= 0, c);
        QCOMPARE(t.rows(), std::size_t(3001));  // 30 s at 100 Hz, both ends
        QVERIFY(t.meta.value("controller") == "paper-ff-pi");
        QVERIFY(t.meta.value("gains").contains("Kp 9 deg/N, Ki 0.05"));
        QVERIFY(t.meta.value("form").startsWith("parallel"));
        // a = ff + fb on every row, inside the rig's limits.
        for (std::size_t i = 0; i < t.rows(); ++i) {
            const double a = t.values("a_deg")[i];
            QVERIFY(a >= 0.0 && a <= 60.0);
            QVERIFY(std::abs(a - t.values("ff_deg")[i] - t.values("fb_deg")[i]) < 1e-9);
        }
        const QJsonObject m = readJson(out + "/metrics.json");
        for (const char* key : {"rmse_N", "iae_Ns", "max_abs_error_N", "saturated_s"})
            QVERIFY2(m.contains(key), key);
        // The metrics are those of the file: recompute the RMSE from the CSV.
        double sq = 0;
        int n = 0;
        for (std::size_t i = 0; i < t.rows(); ++i) {
            const double y = t.values("forward_cycle_N")[i];
            if (std::isnan(y)) continue;
            sq += std::pow(t.values("reference_N")[i] - y, 2);
            ++n;
        }
        QVERIFY(std::abs(std::sqrt(sq / n) - m["rmse_N"].toDouble()) < 1e-9);
        QVERIFY(m["rmse_N"].toDouble() < 0.06);  // feedforward does most of the work
        QVERIFY(r.out.contains("rmse"));

        // Tuned from the FOPDT, with the feedforward looking ahead by L and inverting tau.
        const QString tuned = dir_.filePath("tuned");
        const Run t2 = runFinlab({"track", "--controller", "ff-pi", "--model", static_, "--fopdt", fopdt_, "--rule", "amigo",
                                  "--preview", "fopdt", "--ff-lag", "fopdt", "--reference",
                                  "half-sine:min=0.2,max=0.45,period=10", "--duration", "30", "--out", tuned});
        QVERIFY2(t2.code == 0, qPrintable(t2.err));
        const QJsonObject m2 = readJson(tuned + "/metrics.json");
        QVERIFY(std::abs(m2["gains"].toObject()["Kp"].toDouble() - 30.07) < 0.01);
        QVERIFY2(m2["rmse_N"].toDouble() < m["rmse_N"].toDouble(), qPrintable(QString::number(m2["rmse_N"].toDouble())));
    }

    void trackRefusesWithExitTwo()
    {
        const QString out = dir_.filePath("refused");
        const QStringList base{"track", "--duration", "5", "--out", out};
        const QString hs = "half-sine:min=0.2,max=0.45,period=10";
        struct Case { QStringList args; QString says; };
        const QList<Case> cases = {
            {{"--controller", "ff-pi", "--model", fopdt_, "--reference", hs}, "\"kind\" is 'fopdt'"},
            {{"--controller", "pi", "--fopdt", static_, "--reference", hs}, "\"kind\" is 'static'"},
            {{"--controller", "pi", "--gains", "-5,1", "--reference", hs}, "Kp = -5 must not be negative"},
            {{"--controller", "pi", "--gains", "nan,1", "--reference", hs}, "--gains"},
            {{"--controller", "pi", "--gains", "10,inf", "--reference", hs}, "--gains"},
            {{"--controller", "pi", "--gains", "10,x", "--reference", hs}, "--gains: 'x' is not a number"},
            {{"--controller", "p", "--gains", "10,1", "--reference", hs}, "takes Kp only"},
            {{"--controller", "ff-pi", "--model", static_, "--reference", "half-sine:min=0.2,max=0.8,period=10"},
             "beyond the rig's reach"},
            {{"--controller", "pi", "--fopdt", fopdt_, "--reference", "step:to=0.7"}, "the FOPDT gain gives at most"},
            {{"--controller", "ff-pi", "--model", static_, "--reference", "step:from=-0.1,to=0.3"}, "below 0 N"},
            {{"--controller", "ff-pi", "--reference", hs}, "needs the static model"},
            {{"--controller", "smith-pi", "--reference", hs}, "needs the FOPDT model"},
            {{"--controller", "pid", "--reference", hs}, "--gains: give Kp,Ki,Kd"},
            {{"--controller", "lqr", "--reference", hs}, "unknown controller"},
            {{"--controller", "pi", "--reference", "zigzag:a=1"}, "unknown kind"},
            {{"--controller", "pi", "--reference", hs, "--b", "30"}, "b = 30"},
            {{"--controller", "pi", "--reference", hs, "--f", "25"}, "above the limit"},
            // At 3 Hz the servo speed limit leaves a <= 28 deg: the static model reaches less.
            {{"--controller", "ff-pi", "--model", static_, "--reference", hs, "--f", "3"}, "with a <= 28 deg"},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(base + c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + " -> " + QString::number(r.code) + " " + r.err));
            QVERIFY2(r.err.contains(c.says), qPrintable(c.args.join(' ') + " -> " + r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QVERIFY(!QFile::exists(out + "/track.csv"));
    }

    void autoChainBeatsThePaperFfPi()
    {
        // The whole chain on the simulated rig; the reference spans most of the fin's range
        // (the paper gives neither its half-sine's levels nor its period).
        const QString out = dir_.filePath("auto");
        const Run r = runFinlab({"track", "--rig", "sim", "--seed", "1", "--auto", "--reference",
                                 "half-sine:min=0.15,max=0.5,period=10", "--duration", "60", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const char* sub : {"auto", "paper_ff_pi"}) {
            QVERIFY2(QFile::exists(out + "/" + sub + "/track.csv"), sub);
            QVERIFY2(readJson(out + "/" + sub + "/metrics.json").contains("rmse_N"), sub);
        }
        // The identified models are written and are of the right kinds.
        QCOMPARE(readJson(out + "/auto/static.json")["kind"].toString(), QString("static"));
        const QJsonObject fopdt = readJson(out + "/auto/fopdt.json");
        QCOMPARE(fopdt["kind"].toString(), QString("fopdt"));
        QVERIFY(std::abs(fopdt["K"].toDouble() - 0.0092) < 0.0015);  // the simulator's slope, 0.0092 N/deg
        const QJsonObject c = readJson(out + "/comparison.json");
        const QJsonObject a = c["auto"].toObject(), paper = c["paper_ff_pi"].toObject();
        QVERIFY(a.contains("controller") && a.contains("gains") && a.contains("rmse_N"));
        QCOMPARE(paper["gains"].toObject()["Kp"].toDouble(), 9.0);
        // Same run length and seed: both files have the same rows and times.
        CsvTable ta, tp;
        QString e;
        QVERIFY(CsvTable::read(out + "/auto/track.csv", &ta, &e));
        QVERIFY(CsvTable::read(out + "/paper_ff_pi/track.csv", &tp, &e));
        QCOMPARE(ta.rows(), tp.rows());
        QCOMPARE(ta.meta.value("seed"), tp.meta.value("seed"));
        // The metrics agree with the files.
        QCOMPARE(readJson(out + "/auto/metrics.json")["rmse_N"].toDouble(), a["rmse_N"].toDouble());
        QVERIFY2(a["rmse_N"].toDouble() <= 0.5 * paper["rmse_N"].toDouble(),
                 qPrintable(QString("auto %1 N vs paper %2 N").arg(a["rmse_N"].toDouble()).arg(paper["rmse_N"].toDouble())));
        QVERIFY(r.out.contains("ratio"));
        // --auto is the simulator's only.
        const Run hw = runFinlab({"track", "--rig", "ft300:/dev/null", "--auto", "--reference", "step:to=0.3", "--duration",
                                  "5", "--out", dir_.filePath("hw")});
        QCOMPARE(hw.code, 2);
        QVERIFY2(hw.err.contains("simulated rig only"), qPrintable(hw.err));
    }

    void trackStopsWithTheTailCentredAndKeepsTheRows()
    {
        const QString out = dir_.filePath("stopped");
        QProcess p;
        p.start(FINLAB_BIN, {"track", "--controller", "paper-ff-pi", "--model", static_, "--reference",
                             "half-sine:min=0.2,max=0.45,period=10", "--duration", "100000", "--out", out});
        QVERIFY(p.waitForStarted());
        // Wait for the first flushed rows, then stop it like Ctrl-C (SIGTERM takes the same path).
        for (int i = 0; i < 200 && QFileInfo(out + "/track.csv").size() < 20000; ++i)
            QTest::qWait(20);
        p.terminate();
        QVERIFY(p.waitForFinished(20000));
        QCOMPARE(p.exitCode(), 1);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("tail is centred"));
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(out + "/track.csv", &t, &e), qPrintable(e));
        QVERIFY(t.rows() > 100);
        QCOMPARE(readJson(out + "/metrics.json")["completed"].toBool(), false);
    }
};

QTEST_GUILESS_MAIN(TestControlCli)
#include "tst_control_cli.moc"
