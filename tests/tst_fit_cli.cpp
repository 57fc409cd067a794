// `finlab fit` and `finlab fit-step` end to end: step and modulated runs recorded on the
// simulated rig through the acquisition pipeline into samples CSVs, then fitted by the real
// binary, and its refusals of bad input.
#include "support/finlab_process.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <functional>
#include <numbers>

#include "identification/static_inverse.h"
#include "io/sample_csv.h"
#include "rig/acquisition.h"
#include "rig/sim/sim_rig.h"
#include "support/analysis_sessions.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
// Records `seconds` of the simulated rig to a samples CSV, commanding at every sample the
// waveform `schedule` gives for the time since the start: the same event-driven path an
// experiment runner takes.
class ScheduledRecorder final : public SampleConsumer {
public:
    using Schedule = std::function<TailWaveform(double)>;
    ScheduledRecorder(Rig& rig, SampleCsvWriter& w, Schedule s, double t0) : rig_(rig), writer_(w), schedule_(s), t0_(t0) {}
    void consume(const ProcessedSample& s) override
    {
        ProcessedSample row = s;
        row.raw.t_s = std::round((s.raw.t_s - t0_) * 1e6) / 1e6;
        writer_.write(row);
        const TailWaveform next = schedule_(row.raw.t_s + 0.01);
        QString error;
        if (!(next == last_) && !rig_.setWaveform(next, &error))
            qFatal("%s", qPrintable(error));
        last_ = next;
    }

private:
    Rig& rig_;
    SampleCsvWriter& writer_;
    Schedule schedule_;
    double t0_;
    TailWaveform last_;
};

void recordSchedule(const QString& path, double seconds, const ScheduledRecorder::Schedule& schedule, quint64 seed)
{
    SimRigConfig config;
    config.seed = seed;
    SimRig rig(config);
    AcquisitionPipeline pipeline;
    AcquisitionLoop loop(rig, pipeline);
    QString error;
    QVERIFY(rig.open(&error));
    QVERIFY(loop.tare(2.0, &error));
    QVERIFY(rig.setWaveform(schedule(0.0), &error));
    SampleCsvHeader header;
    header.rig = rig.metadata();
    header.tare = pipeline.tare();
    SampleCsvWriter writer;
    QVERIFY2(writer.open(path, header, &error), qPrintable(error));
    ScheduledRecorder recorder(rig, writer, schedule, loop.last().raw.t_s + 0.01);
    loop.addConsumer(&recorder);
    const quint64 rows = quint64(std::llround(seconds * rig.sampleRateHz()));
    QVERIFY(loop.runUntil([&](const ProcessedSample&) { return writer.rows() >= rows; }, &error));
    rig.close();
    QVERIFY(writer.close(&error));
}

// Amplitude steps 0 -> 40 deg at 1.4 Hz, b = 0: 4 s at rest, then `repeats` times 5 s up, 5 s down.
TailWaveform ampStep(double t, int repeats)
{
    const double since = t - 4.0;
    const bool up = since >= 0 && since < repeats * 10.0 && std::fmod(since, 10.0) < 5.0;
    return {up ? 40.0 : 0.0, 0.0, 1.4};
}

void writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}
}  // namespace

class TestFitCli : public QObject {
    Q_OBJECT
private slots:
    // PAPER-TARGETS item 10: K = 0.00912 N/deg, L = 0.28 s, tau = 0.34 s, each within 20 %, from
    // the least-squares fit of the cycle-averaged forward force (docs/SIMULATOR.md). The two-point
    // start only has to be in the neighbourhood: it reads the one-cycle ramp as more lag.
    void amplitudeStepOnTheSimulatedRigMatchesThePaper()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("step.csv"), json = dir.filePath("step.json");
        recordSchedule(csv, 34.0, [](double t) { return ampStep(t, 3); }, 1);
        const Run r = runFinlab({"fit-step", "--in", csv, "--input", "a_deg", "--output", "forward_cycle_N", "--json",
                                 json, "--residuals", dir.filePath("res.csv")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        qInfo("%s", qPrintable(r.out.trimmed()));
        QVERIFY2(r.out.contains("6 steps in 1 record"), qPrintable(r.out));
        QVERIFY2(r.out.contains(QRegularExpression("\\(\\d+ skipped: an empty cell")), qPrintable(r.out));
        const QJsonObject o = readJson(json);
        QCOMPARE(o["kind"].toString(), QString("fopdt"));
        const QJsonObject start = o["start"].toObject();
        QVERIFY(std::abs(start["K"].toDouble() - 0.00912) < 0.2 * 0.00912);
        QVERIFY(start["tau_s"].toDouble() > 0.2 && start["tau_s"].toDouble() < 0.6);
        QVERIFY(start["L_s"].toDouble() > 0.15 && start["L_s"].toDouble() < 0.45);
        const double K = o["K"].toDouble(), tau = o["tau_s"].toDouble(), L = o["L_s"].toDouble();
        QVERIFY2(std::abs(K - 0.00912) < 0.2 * 0.00912, qPrintable(QString::number(K)));
        QVERIFY2(std::abs(tau - 0.34) < 0.2 * 0.34, qPrintable(QString::number(tau)));
        QVERIFY2(std::abs(L - 0.28) < 0.2 * 0.28, qPrintable(QString::number(L)));
        QVERIFY(o["fit_percent"].toDouble() > 80);
        QVERIFY(o["K_se"].toDouble() > 0 && o["K_se"].toDouble() < 0.05 * K);
        QVERIFY(o["tau_se"].toDouble() > 0 && o["tau_se"].toDouble() < 0.1 * tau);
        QVERIFY(o["L_se"].toDouble() > 0 && o["L_se"].toDouble() < 0.1 * L);
        QVERIFY(QFile::exists(dir.filePath("res.csv")));

        // The force magnitude hypot(forward, lateral), the paper's quantity: the same gain.
        const Run m = runFinlab({"fit-step", "--in", csv, "--input", "a_deg", "--output",
                                 "forward_cycle_N,lateral_cycle_N", "--json", json});
        QVERIFY2(m.code == 0, qPrintable(m.err));
        qInfo("%s", qPrintable(m.out.trimmed()));
        QVERIFY(std::abs(readJson(json)["K"].toDouble() - 0.00912) < 0.2 * 0.00912);
    }

    void repeatsInSeparateFilesFitJointly()
    {
        QTemporaryDir dir;
        QStringList args{"fit-step", "--input", "a_deg", "--output", "forward_cycle_N", "--json", dir.filePath("j.json")};
        for (quint64 seed : {2, 3}) {
            const QString csv = dir.filePath(QString("step%1.csv").arg(seed));
            recordSchedule(csv, 14.0, [](double t) { return ampStep(t, 1); }, seed);
            args << "--in" << csv;
        }
        const Run r = runFinlab(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("4 steps in 2 records"), qPrintable(r.out));
        const QJsonObject o = readJson(dir.filePath("j.json"));
        QCOMPARE(o["offsets"].toArray().size(), 2);
        QVERIFY(std::abs(o["K"].toDouble() - 0.00912) < 0.2 * 0.00912);
    }

    // PAPER-TARGETS items 8 and 9: the basket table on the amplitude-and-offset sweep.
    void basketComparisonOnTheModulatedSweep()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("sweep.csv");
        // a + |b| <= 60 needs 40 - |b| where the paper prints 40 - b.
        recordSchedule(csv, 500.0, [](double t) {
            const double b = 20 * std::sin(2 * std::numbers::pi * 0.002 * t);
            return TailWaveform{20 + std::abs((40 - std::abs(b)) * std::sin(2 * std::numbers::pi * 0.004 * t)), b, 1.4};
        }, 1);
        for (const QString target : {"forward_cycle_N", "lateral_cycle_N"}) {
            const QString json = dir.filePath(target + ".json");
            const Run r = runFinlab({"fit", "--in", csv, "--target", target, "--compare", "--json", json});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            qInfo("%s", qPrintable(r.out.trimmed()));
            const QJsonObject o = readJson(json);
            QCOMPARE(o["kind"].toString(), QString("static_comparison"));
            const QJsonArray baskets = o["baskets"].toArray();
            QCOMPARE(baskets.size(), 6);
            const QJsonObject first = baskets[0].toObject();
            for (const char* k : {"terms", "coefficients", "mae_percent", "rmse", "r2", "aic", "bic", "cv_mae_percent",
                                  "cond_x", "cond_xtx", "cond_xtx_scaled", "rank"})
                QVERIFY2(first.contains(k), k);
            QCOMPARE(first["kind"].toString(), QString("static"));
            QVERIFY(first["coefficients"].toObject().contains("1"));
            // Forward force follows a, side force follows b: {a, b} already explains most of it.
            QVERIFY2(first["r2"].toDouble() > 0.8, qPrintable(QString::number(first["r2"].toDouble())));
            QVERIFY(first["mae_percent"].toDouble() < 12);
            QVERIFY(o["recommended"].toObject()["cv_mae_percent"].toDouble() > 0);
            QVERIFY(r.out.contains("recommended:"));
        }
        // The sign of the dependence: forward rises with a, side force follows -0.866 b in angle.
        const QJsonObject f = readJson(dir.filePath("forward_cycle_N.json"))["baskets"].toArray()[0].toObject();
        QVERIFY(f["coefficients"].toObject()["a"].toDouble() > 0.005);
        const QJsonObject s = readJson(dir.filePath("lateral_cycle_N.json"))["baskets"].toArray()[0].toObject();
        QVERIFY(s["coefficients"].toObject()["b"].toDouble() < 0);

        // Feedforward from the written file: the recommended basket, inverted for 0.3 N.
        StaticModel model;
        QString error;
        QVERIFY2(loadStaticModel(dir.filePath("forward_cycle_N.json"), &model, &error), qPrintable(error));
        const StaticModelInverse inverse(model, RigLimits{});
        FeedforwardCommand cmd;
        QVERIFY2(inverse.amplitudeFor(0.3, 0.0, 1.4, &cmd, &error), qPrintable(error));
        qInfo("feedforward: 0.3 N at b = 0, f = 1.4 Hz needs a = %.2f deg", cmd.a_deg);
        QVERIFY(std::abs(model.steadyState(cmd.a_deg, 0.0) - 0.3) < 1e-9);
        QVERIFY(cmd.a_deg > 25 && cmd.a_deg < 45);  // about 0.3 / 0.0092 = 33 deg on the simulated tank
        QVERIFY(!inverse.amplitudeFor(0.3, 0.0, 3.0, &cmd, &error));  // a <= 28 deg at 3 Hz
        QVERIFY(!loadStaticModel(dir.filePath("missing.json"), &model, &error));
    }

    // PAPER-TARGETS item 7: with b held at 0 every b term is dependent, and said so.
    void amplitudeOnlySweepReportsTheBTermsAsDependent()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("amp.csv"), json = dir.filePath("amp.json");
        recordSchedule(csv, 200.0, [](double t) {
            return TailWaveform{20 + std::abs(40 * std::sin(2 * std::numbers::pi * 0.005 * t)), 0.0, 1.4};
        }, 1);
        const Run r = runFinlab({"fit", "--in", csv, "--target", "forward_cycle_N", "--basket", "a,b,a2", "--json", json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        qInfo("%s", qPrintable(r.out.trimmed()));
        QVERIFY2(r.out.contains("rank-deficient basket: b"), qPrintable(r.out));
        const QJsonObject o = readJson(json);
        QCOMPARE(o["rank"].toInt(), 3);
        QCOMPARE(o["rank_deficient"].toBool(), true);
        QVERIFY(o["coefficients"].toObject()["b"].isNull());
        QCOMPARE(o["dependent_terms"].toArray().first().toString(), QString("b"));
        QVERIFY(o["coefficients"].toObject()["a"].isDouble());
        QVERIFY(o["r2"].toDouble() > 0.9);
    }

    void exactCsvIsRecoveredThroughTheCommand()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("exact.csv");
        QByteArray text = "# made: by hand\nt_s,a_deg,b_deg,y\n";
        for (int i = 0; i < 50; ++i) {
            const double a = 10 + i, b = std::sin(i * 0.7) * 10;
            text += QByteArray::number(i * 0.1) + "," + QByteArray::number(a, 'g', 17) + "," + QByteArray::number(b, 'g', 17)
                    + "," + QByteArray::number(0.25 + 0.01 * a - 0.003 * b + 2e-4 * a * b, 'g', 17) + "\n";
        }
        text += "5.0,60,0,\n";  // an empty target cell: skipped and counted
        writeFile(csv, text);
        const Run r = runFinlab({"fit", "--in", csv, "--target", "y", "--basket", "a,b,a*b", "--json", dir.filePath("e.json")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("1 of 51 skipped"), qPrintable(r.out));
        const QJsonObject c = readJson(dir.filePath("e.json"))["coefficients"].toObject();
        QVERIFY(std::abs(c["1"].toDouble() - 0.25) < 1e-9 * 0.25);
        QVERIFY(std::abs(c["a"].toDouble() - 0.01) < 1e-9 * 0.01);
        QVERIFY(std::abs(c["b"].toDouble() + 0.003) < 1e-9 * 0.003);
        QVERIFY(std::abs(c["a*b"].toDouble() - 2e-4) < 1e-9 * 2e-4);
    }

    void badInputExitsTwoWithAClearLine()
    {
        QTemporaryDir dir;
        const QString good = dir.filePath("good.csv"), few = dir.filePath("few.csv"), flat = dir.filePath("flat.csv"),
                      text = dir.filePath("text.csv"), out = dir.filePath("o.json");
        QByteArray g = "t_s,a_deg,b_deg,y\n", fl = "t_s,a_deg,y\n";
        for (int i = 0; i < 100; ++i) {
            g += QByteArray::number(i * 0.01) + "," + QByteArray::number(20 + i % 7) + ",0," + QByteArray::number(i % 5) + "\n";
            fl += QByteArray::number(i * 0.01) + ",40," + QByteArray::number(0.3 + 0.001 * (i % 3)) + "\n";
        }
        writeFile(good, g);
        writeFile(few, "t_s,a_deg,b_deg,y\n0,1,0,1\n0.01,2,0,2\n0.02,3,0,\n0.03,4,0,5\n");
        writeFile(flat, fl);
        writeFile(text, "t_s,a_deg,y\n0,1,2\n0.01,x,3\n");
        const QString infinite = dir.filePath("inf.csv"), bom = dir.filePath("bom.csv");
        writeFile(infinite, "t_s,a_deg,y\n0,1,2\n0.01,2,inf\n");
        // A byte-order mark before FinLab's metadata lines, as a spreadsheet saves the file.
        writeFile(bom, "\xEF\xBB\xBF# software: FinLab 0.1.0\n" + g.mid(0, g.indexOf('\n') + 1) + "0,x,0,1\n");
        struct Case { QStringList args; QString says; };
        const QList<Case> cases = {
            {{"fit", "--in", good, "--target", "thrust", "--json", out}, "no column 'thrust'"},
            {{"fit", "--in", good, "--target", "y", "--basket", "a,c", "--json", out}, "--basket: term 'c'"},
            {{"fit", "--in", few, "--target", "y", "--json", out}, "3 usable rows"},
            {{"fit", "--in", text, "--target", "y", "--json", out}, "text.csv:3: column 'a_deg': 'x' is not a number"},
            {{"fit", "--in", infinite, "--target", "y", "--json", out}, "inf.csv:3: column 'y': 'inf' is not a number"},
            {{"fit-step", "--in", infinite, "--input", "a_deg", "--output", "y", "--json", out}, "inf.csv:3: column 'y'"},
            {{"fit", "--in", bom, "--target", "y", "--json", out}, "bom.csv:3: column 'a_deg': 'x' is not a number"},
            {{"fit", "--in", dir.filePath("none.csv"), "--target", "y", "--json", out}, "no such file"},
            {{"fit", "--in", good, "--target", "y"}, "--json"},
            {{"fit", "--in", good, "--target", "y", "--json", out, "--folds", "1"}, "--folds"},
            {{"fit-step", "--in", flat, "--input", "a_deg", "--output", "y", "--json", out}, "never steps"},
            {{"fit-step", "--in", flat, "--input", "b_deg", "--output", "y", "--json", out}, "no column 'b_deg'"},
            {{"fit-step", "--in", few, "--input", "a_deg", "--output", "y", "--json", out}, "3 usable rows"},
            {{"fit-step", "--in", flat, "--input", "a_deg", "--output", "y"}, "--json"},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + " -> " + QString::number(r.code) + " " + r.err));
            QVERIFY2(r.err.contains(c.says), qPrintable(c.says + " not in: " + r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestFitCli)
#include "tst_fit_cli.moc"
