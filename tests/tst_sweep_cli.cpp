// `finlab sweep`, `modulate` and `step` end to end: the real binary, its session folders, its
// messages, and a sweep killed outright that resumes to the same results.
#include "support/finlab_process.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <csignal>

#include "io/csv_table.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
int journalLines(const QString& dir)
{
    QFile f(dir + "/journal.jsonl");
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    return static_cast<int>(f.readAll().count('\n'));
}

// Starts a sweep and stops it with `signal` once its journal holds at least `tests` tests.
int interruptAfter(const QStringList& args, const QString& dir, int tests, int signal, QString* out)
{
    QProcess p;
    p.start(FINLAB_BIN, args);
    if (!p.waitForStarted())
        qFatal("cannot start finlab");
    while (journalLines(dir) < tests && p.state() == QProcess::Running)
        QThread::usleep(500);
    ::kill(static_cast<pid_t>(p.processId()), signal);
    p.waitForFinished(60000);
    *out = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
    return p.exitStatus() == QProcess::CrashExit ? -1 : p.exitCode();
}

QString writePlan(const QTemporaryDir& dir, const QString& name, const QByteArray& json)
{
    QFile f(dir.filePath(name));
    f.open(QIODevice::WriteOnly);
    f.write(json);
    return f.fileName();
}

// A plan of ~500 tests: long enough to be stopped partway, short enough for a test.
const QByteArray kMediumPlan = R"({"name": "medium", "a_deg": {"from": 10, "to": 60, "step": 10},
    "b_deg": {"from": -20, "to": 20, "step": 10}, "f_Hz": {"from": 0.4, "to": 8, "step": 0.2}})";

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(f.readAll()).object();
}

void compareResults(const QString& a_path, const QString& b_path)
{
    CsvTable a, b;
    QString e;
    QVERIFY2(CsvTable::read(a_path, &a, &e), qPrintable(e));
    QVERIFY2(CsvTable::read(b_path, &b, &e), qPrintable(e));
    QCOMPARE(a.columns, b.columns);
    QCOMPARE(a.rows(), b.rows());
    // A resumed run restarts the rig's clock, so a force can round to the neighbouring sensor
    // count in one sample of a test (0.001 N*m / 0.15 m over ~300 samples: 2e-5 N on a mean).
    // Forces must agree to a tenth of the FT300's 0.01 N resolution; the angle of a near-zero
    // force to 0.05 deg;
    // everything else (test, a, b, f) exactly.
    double worst = 0;
    for (int c = 0; c < a.columns.size(); ++c) {
        const QString& name = a.columns[c];
        const double tolerance = name.endsWith("_N") ? 1e-3 : name == "angle_deg" ? 0.05 : 1e-12;
        for (std::size_t r = 0; r < a.rows(); ++r) {
            const double d = std::abs(a.data[c][r] - b.data[c][r]);
            if (name.endsWith("_N")) worst = std::max(worst, d);
            QVERIFY2(d <= tolerance, qPrintable(QString("%1 row %2 differs by %3").arg(name).arg(r).arg(d)));
        }
    }
    qInfo("%zu rows; largest force difference between the runs: %.3g N", a.rows(), worst);
}
}  // namespace

class TestSweepCli : public QObject {
    Q_OBJECT
private slots:
    void sweepWritesASession()
    {
        QTemporaryDir dir;
        const QString plan = writePlan(dir, "small.json", R"({"name": "small", "a_deg": {"from": 20, "to": 60, "step": 10},
            "b_deg": {"from": -20, "to": 20, "step": 10}, "f_Hz": {"from": 1.0, "to": 1.8, "step": 0.2}})");
        const QString out = dir.filePath("s");
        const Run r = runFinlab({"sweep", "--rig", "sim", "--plan", plan, "--out", out, "--seed", "4"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("estimated tank time"));
        QVERIFY(r.out.contains("left"));
        QVERIFY2(r.out.contains("best regime: a = 60 deg, b = 0 deg, f = 1.4 Hz"), qPrintable(r.out));
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(out + "/results.csv", &t, &e), qPrintable(e));
        const QStringList wanted{"test", "a_deg", "b_deg", "f_Hz", "forward_N", "lateral_N", "forward_sd_N",
                                 "lateral_sd_N", "magnitude_N", "angle_deg"};
        QCOMPARE(t.columns.mid(0, wanted.size()), wanted);
        QCOMPARE(t.rows(), std::size_t(journalLines(out)));
        const QJsonObject summary = readJson(out + "/summary.json");
        QCOMPARE(summary.value("tests").toInt(), int(t.rows()));
        const QJsonObject best = summary.value("best").toObject();
        QCOMPARE(best.value("a_deg").toDouble(), 60.0);
        QCOMPARE(best.value("f_Hz").toDouble(), 1.4);
        for (const char* key : {"a_deg", "b_deg", "f_Hz", "forward_N"})
            QVERIFY2(best.contains(key), key);
        const QJsonObject c = summary.value("controllable").toObject();
        QCOMPARE(c.value("f_Hz").toDouble(), 1.4);
        QCOMPARE(c.value("a_min_deg").toDouble(), 20.0);
        QCOMPARE(c.value("a_max_deg").toDouble(), 60.0);
        QVERIFY(summary.value("negative_share").isDouble());
        QVERIFY(summary.value("experiment_time_s").toDouble() > 0);
        const QJsonObject meta = readJson(out + "/metadata.json");
        for (const char* key : {"rig", "fin", "plan", "seed", "software", "started_utc"})
            QVERIFY2(meta.contains(key), key);
        QCOMPARE(meta.value("seed").toString(), QString("4"));
        CsvTable samples;
        QVERIFY2(CsvTable::read(out + "/samples.csv", &samples, &e), qPrintable(e));
        QVERIFY(samples.rows() > 10000);
        // Each sample names its test; the measured ones are exactly those behind each mean.
        const auto& test = samples.values("test");
        const auto& measured = samples.values("measured");
        const auto& forward = samples.values("forward_N");
        std::vector<double> count(t.rows()), sum(t.rows());
        for (std::size_t i = 0; i < samples.rows(); ++i)
            if (measured[i] == 1.0) {
                count[std::size_t(test[i])] += 1;
                sum[std::size_t(test[i])] += forward[i];
            }
        for (std::size_t k = 0; k < t.rows(); ++k) {
            QCOMPARE(count[k], t.values("samples")[k]);
            QVERIFY(std::abs(sum[k] / count[k] - t.values("forward_N")[k]) < 1e-5);  // the CSV keeps micronewtons
        }
        // A second start in the same folder would overwrite the session: refused.
        const Run again = runFinlab({"sweep", "--plan", plan, "--out", out});
        QCOMPARE(again.code, 2);
        QVERIFY(again.err.contains("--resume"));
        // Resuming a finished sweep runs nothing and writes nothing: no new file, and every file
        // byte for byte as it was (before: metadata.json gained a resume time).
        const QStringList before = QDir(out).entryList(QDir::Files);
        auto contents = [&] {
            QList<QByteArray> all;
            for (const QString& name : before) {
                QFile f(QDir(out).filePath(name));
                all.append(f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("unreadable"));
            }
            return all;
        };
        const QList<QByteArray> bytes_before = contents();
        const Run finished = runFinlab({"sweep", "--out", out, "--resume"});
        QVERIFY2(finished.code == 0, qPrintable(finished.err));
        QVERIFY2(finished.out.contains("is complete (90 tests): nothing to resume"), qPrintable(finished.out));
        QCOMPARE(QDir(out).entryList(QDir::Files), before);
        QVERIFY(contents() == bytes_before);
    }

    void killedSweepResumesToTheSameResults()
    {
        QTemporaryDir dir;
        const QString plan = writePlan(dir, "medium.json", kMediumPlan);
        const QString whole = dir.filePath("whole"), killed = dir.filePath("killed");
        const QStringList common{"sweep", "--plan", plan, "--seed", "11", "--no-samples"};
        Run r = runFinlab(common + QStringList{"--out", whole});
        QVERIFY2(r.code == 0, qPrintable(r.err));

        QString output;
        QCOMPARE(interruptAfter(common + QStringList{"--out", killed}, killed, 40, SIGKILL, &output), -1);
        const int kept = journalLines(killed);
        CsvTable total;
        QString e;
        QVERIFY(CsvTable::read(whole + "/results.csv", &total, &e));
        qInfo("killed after %d of %zu tests", kept, total.rows());
        QVERIFY(kept >= 40 && std::size_t(kept) < total.rows());
        QVERIFY(!QFile::exists(killed + "/summary.json"));

        r = runFinlab({"sweep", "--out", killed, "--resume"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QString("resuming plan medium (grid) in %1: %2 tests done").arg(killed).arg(kept)),
                 qPrintable(r.out));
        compareResults(whole + "/results.csv", killed + "/results.csv");
        QCOMPARE(readJson(killed + "/summary.json").value("best"), readJson(whole + "/summary.json").value("best"));
        QCOMPARE(readJson(killed + "/metadata.json").value("resumed_utc").toArray().size(), 1);
    }

    void ctrlCStopsWithTheJournalIntact()
    {
        QTemporaryDir dir;
        const QString plan = writePlan(dir, "medium.json", kMediumPlan);
        const QString out = dir.filePath("s");
        QString output;
        const int code = interruptAfter({"sweep", "--plan", plan, "--out", out, "--no-samples"}, out, 10, SIGINT, &output);
        QCOMPARE(code, 1);
        QVERIFY2(output.contains("interrupted after") && output.contains("--resume"), qPrintable(output));
        const int kept = journalLines(out);
        CsvTable t;
        QString e;
        QVERIFY(CsvTable::read(out + "/results.csv", &t, &e));
        QCOMPARE(t.rows(), std::size_t(kept));
        // Resuming with another seed would mix two noise streams: refused.
        const Run r = runFinlab({"sweep", "--out", out, "--resume", "--seed", "5"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--seed"), qPrintable(r.err));
    }

    void badPlansExitTwoNamingTheField()
    {
        QTemporaryDir dir;
        struct Case { QByteArray json; QString says; };
        const QList<Case> cases = {
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}, "repeats": 3})", "repeats: unknown key"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": 20, "to": -20, "step": 10},
                 "f_Hz": {"from": 1, "to": 2, "step": 0.2}})", "b_deg: empty range"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},
                 "f_Hz": {"from": 1, "to": 25, "step": 0.2}})", "f_Hz.to: 25 is outside the limit f <= 20 Hz"},
            {R"({"a_deg": {"from": 10, "to": 60, "step": 10}, "b_deg": {"from": -20, "to": 20, "step": 10},)", "not a JSON object"},
        };
        int i = 0;
        for (const Case& c : cases) {
            const QString plan = writePlan(dir, QString("bad%1.json").arg(i), c.json);
            const QString out = dir.filePath(QString("out%1").arg(i++));
            const Run r = runFinlab({"sweep", "--plan", plan, "--out", out});
            QVERIFY2(r.code == 2, qPrintable(c.says + " -> " + QString::number(r.code) + r.err));
            QVERIFY2(r.err.contains(plan + ": ") && r.err.contains(c.says), qPrintable(r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
            QVERIFY(!QFile::exists(out));
        }
        Run r = runFinlab({"sweep", "--plan", "grand", "--out", dir.filePath("x")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--plan"));
        r = runFinlab({"sweep", "--plan", "paper"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--out"));
        r = runFinlab({"sweep", "--out", dir.filePath("none"), "--resume"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("no session to resume"));
        // A preset saved to a file and edited is a plan file like any other.
        const QString saved = dir.filePath("paper.json");
        r = runFinlab({"sweep", "--plan", "paper", "--save-plan", saved});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = runFinlab({"sweep", "--plan", saved, "--speed-limit", "60", "--out", dir.filePath("y")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("limits.speed_limit_deg_Hz"), qPrintable(r.err));
    }

    void modulateRecordsTheProfile()
    {
        QTemporaryDir dir;
        // The default duration covers one period of the offset (500 s).
        const Run r = runFinlab({"modulate", "--rig", "sim", "--profile", "amplitude-offset", "--out", dir.path()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(dir.filePath("samples.csv"), &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(50000));
        QCOMPARE(t.columns.first(), QString("t_s"));
        for (const char* c : {"a_deg", "b_deg", "forward_cycle_N", "lateral_cycle_N", "magnitude_cycle_N", "angle_cycle_deg"})
            QVERIFY2(t.column(c) >= 0, c);
        const auto& a = t.values("a_deg");
        const auto& b = t.values("b_deg");
        double max_sum = 0, max_b = 0;
        for (std::size_t i = 0; i < t.rows(); ++i) {
            max_sum = std::max(max_sum, a[i] + std::abs(b[i]));
            max_b = std::max(max_b, b[i]);
        }
        QVERIFY(max_sum <= 60.0 + 1e-9);
        QVERIFY(max_b > 19.9);  // b = 20 sin(2 pi 0.002 t) peaks at t = 125 s
        // The paper: forward force follows a, side force follows b.
        const auto m = QRegularExpression("forward force vs a: r = ([0-9.-]+); lateral force vs b: r = ([0-9.-]+)").match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY(m.captured(1).toDouble() > 0.9);
        QVERIFY(std::abs(m.captured(2).toDouble()) > 0.9);
        QCOMPARE(readJson(dir.filePath("metadata.json")).value("parameters").toObject().value("profile").toString(),
                 QString("amplitude-offset"));
        // Duration and profile parameters are editable.
        const Run amp = runFinlab({"modulate", "--profile", "amplitude", "--duration", "60", "--a-swing", "30",
                                   "--out", dir.filePath("amp")});
        QVERIFY2(amp.code == 0, qPrintable(amp.err));
        CsvTable ta;
        QVERIFY2(CsvTable::read(dir.filePath("amp/samples.csv"), &ta, &e), qPrintable(e));
        QCOMPARE(ta.rows(), std::size_t(6000));
        QVERIFY(std::abs(*std::max_element(ta.values("a_deg").begin(), ta.values("a_deg").end()) - 50.0) < 0.01);
        QCOMPARE(*std::max_element(ta.values("b_deg").begin(), ta.values("b_deg").end()), 0.0);
        const Run bad = runFinlab({"modulate", "--profile", "amplitude", "--a-swing", "50", "--out", dir.filePath("x")});
        QCOMPARE(bad.code, 2);
        QVERIFY2(bad.err.contains("a = 70"), qPrintable(bad.err));
        // An offset option with the amplitude profile (which holds b at 0) is refused, not ignored.
        for (const char* option : {"--b-amp", "--b-mod"}) {
            const Run offset = runFinlab({"modulate", "--profile", "amplitude", option, "0.01", "--out", dir.filePath("y")});
            QCOMPARE(offset.code, 2);
            QVERIFY2(offset.err.contains(QString(option) + ": only with --profile amplitude-offset"), qPrintable(offset.err));
            QVERIFY(!QFileInfo::exists(dir.filePath("y")));
        }
    }

    void stepRecordsMagnitudeAndAngle()
    {
        QTemporaryDir dir;
        const Run r = runFinlab({"step", "--rig", "sim", "--kind", "amplitude", "--from", "0", "--to", "40", "--repeats",
                                 "2", "--out", dir.path()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const auto m = QRegularExpression("step 2 at t = 20 s: magnitude ([0-9.-]+) -> ([0-9.-]+) N").match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY(std::abs(m.captured(2).toDouble() - 0.365) < 0.05);  // K = 0.00912 N/deg at 40 deg
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(dir.filePath("samples.csv"), &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(3000));
        const auto& a = t.values("a_deg");
        QCOMPARE(a[100], 0.0);
        QCOMPARE(a[600], 40.0);
        QVERIFY(t.column("magnitude_cycle_N") == t.columns.size() - 2);
        const Run off = runFinlab({"step", "--kind", "offset", "--from", "0", "--to", "-20", "--a", "50", "--out", dir.filePath("o")});
        QCOMPARE(off.code, 2);
        QVERIFY2(off.err.contains("--to") && off.err.contains("a = 50"), qPrintable(off.err));
    }

    // Nothing recorded is lost to a second command: a session folder is never written over, an
    // output never replaces an input, and a run refused for its options leaves no folder.
    void outputsNeverOverwriteInputsOrSessions()
    {
        QTemporaryDir dir;
        const QString st = dir.filePath("st");
        const Run first = runFinlab({"step", "--kind", "amplitude", "--from", "20", "--to", "40", "--pre", "2", "--post", "3",
                                     "--out", st});
        QVERIFY2(first.code == 0, qPrintable(first.err));
        QFile samples(st + "/samples.csv");
        QVERIFY(samples.open(QIODevice::ReadOnly));
        const QByteArray recorded = samples.readAll();
        samples.close();
        const QString fopdt = dir.filePath("fopdt.json");
        const Run fit = runFinlab({"fit-step", "--in", st + "/samples.csv", "--input", "a_deg", "--output", "forward_cycle_N",
                                   "--json", fopdt});
        QVERIFY2(fit.code == 0, qPrintable(fit.err));
        struct Case { QStringList args; QString says; };
        const QList<Case> cases = {
            {{"step", "--kind", "offset", "--from", "0", "--to", "10", "--out", st}, "--out: " + st + " already holds a session (metadata.json)"},
            {{"modulate", "--profile", "amplitude", "--out", st}, "already holds a session"},
            {{"sweep", "--plan", "paper", "--out", st}, "--out: " + st + " already holds a session (metadata.json)"},
            {{"track", "--controller", "pi", "--gains", "50,100", "--reference", "step:to=0.3", "--duration", "5", "--out", st},
             "already holds a session"},
            {{"fit", "--in", st + "/samples.csv", "--target", "forward_cycle_N", "--json", st + "/../st/samples.csv"},
             "--json: " + st + "/../st/samples.csv is also the --in file"},
            {{"fit-step", "--in", st + "/samples.csv", "--input", "a_deg", "--output", "forward_cycle_N", "--json", st + "/samples.csv"},
             "is also the --in file"},
            {{"fit-step", "--in", st + "/samples.csv", "--input", "a_deg", "--output", "forward_cycle_N", "--json",
              dir.filePath("o.json"), "--residuals", dir.filePath("o.json")},
             "--residuals: " + dir.filePath("o.json") + " is also the --json file"},
            {{"tune", "--model", fopdt, "--json", fopdt}, "--json: " + fopdt + " is also the --model file"},
            {{"plot", "--in", st + "/samples.csv", "--y", "forward_N", "--out", st + "/samples.csv"}, "is also the --in file"},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + " -> " + QString::number(r.code) + ": " + r.err));
            QVERIFY2(r.err.contains(c.says), qPrintable(r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QVERIFY(samples.open(QIODevice::ReadOnly));
        QVERIFY(samples.readAll() == recorded);
        QVERIFY(!QFileInfo::exists(st + "/track.csv") && !QFileInfo::exists(dir.filePath("o.json")));
    }

    // A session folder another run holds (DIR.lock beside it) is refused by every command that
    // writes one, naming that run, and under any spelling of the folder; once it is free a run
    // writes there and its lock goes with it. A .lock that is not a run's is named.
    void aSessionFolderBeingWrittenIsNotWrittenTwice()
    {
        QTemporaryDir dir;
        const QString held = dir.filePath("held");
        QVERIFY(QDir().mkdir(held));
        const QString alias = dir.filePath("alias");
        QVERIFY(QFile::link(held, alias));
        QLockFile first(held + ".lock");  // as a first run holds it
        first.setStaleLockTime(0);
        QVERIFY(first.tryLock(0));
        const QStringList step = {"step", "--kind", "amplitude", "--from", "20", "--to", "40", "--pre", "2", "--post", "3"};
        struct Case { QStringList args; QString out; };
        const QList<Case> cases = {
            {step, held},
            {step, alias},
            {step, dir.filePath("sub/../held")},
            {{"modulate", "--profile", "amplitude"}, held},
            {{"track", "--controller", "pi", "--gains", "50,100", "--reference", "step:to=0.3", "--duration", "5"}, held},
            {{"track", "--auto", "--reference", "step:to=0.3", "--duration", "5"}, held},
            {{"sweep", "--plan", "paper"}, held},
            {{"sweep", "--resume"}, held},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(c.args + QStringList{"--out", c.out});
            const QString says = "--out: " + c.out + " is being written by another";
            QVERIFY2(r.code == 2 && r.err.contains(says) && r.err.contains(held + ".lock")
                         && r.err.contains(QString("(process %1 on ").arg(QCoreApplication::applicationPid()))
                         && r.err.trimmed().count('\n') == 0,
                     qPrintable(c.args.join(' ') + " -> " + QString::number(r.code) + ": " + r.err));
        }
        QVERIFY(QDir(held).isEmpty(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot));
        // A ".." after a link goes up from where the link points, existing folder or new: the
        // file system's path, not the spelling's.
        QVERIFY(QDir().mkpath(dir.filePath("real/inner")) && QDir().mkdir(dir.filePath("real/held")));
        QVERIFY(QFile::link(dir.filePath("real/inner"), dir.filePath("lnk")));
        for (const QString name : {"held", "new"}) {
            QLockFile other_run(dir.filePath("real/" + name + ".lock"));
            other_run.setStaleLockTime(0);
            QVERIFY(other_run.tryLock(0));
            const QString spelled = dir.filePath("lnk/../" + name);
            const Run r = runFinlab(step + QStringList{"--out", spelled});
            QVERIFY2(r.code == 2 && r.err.contains("--out: " + spelled + " is being written by another"),
                     qPrintable(name + " -> " + QString::number(r.code) + ": " + r.err));
        }
        QVERIFY(!QFileInfo::exists(dir.filePath("real/new")) && !QFileInfo::exists(dir.filePath("new")));
        first.unlock();
        const QString other = dir.filePath("other");
        QFile foreign(other + ".lock");
        QVERIFY(foreign.open(QIODevice::WriteOnly) && foreign.write("notes\n") > 0);
        foreign.close();
        const Run beside_foreign = runFinlab(step + QStringList{"--out", other});
        QCOMPARE(beside_foreign.code, 2);
        QVERIFY2(beside_foreign.err.contains("--out: " + other + ".lock exists and is not a session's lock; remove it, or give a new folder"),
                 qPrintable(beside_foreign.err));
        QVERIFY(!QFileInfo::exists(other));
        const Run free = runFinlab(step + QStringList{"--out", held});
        QVERIFY2(free.code == 0, qPrintable(free.err));
        QVERIFY(QFileInfo::exists(held + "/samples.csv"));
        QVERIFY(!QFileInfo::exists(held + ".lock"));
    }

    // Numbers far beyond any run (a week; a tare of ten minutes; a simulated response of an
    // hour), an option given twice, and a rig that cannot drive the tail: refused at once, with
    // no folder left behind, instead of filling the disk, running out of memory or taring first.
    void runawayNumbersAndRepeatedOptionsAreRefusedUpFront()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("new/x");  // not even the folder above it is made
        struct Case { QStringList args; QString says; };
        const QList<Case> cases = {
            {{"record", "--a", "30", "--f", "1", "--duration", "1e300", "--out", out}, "--duration: give a recording length greater than 0 s and at most 604800 s"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--tare", "1e12", "--out", out}, "--tare: give 0 to 600 s"},
            {{"record", "--a", "30", "--a", "40", "--f", "1", "--duration", "1", "--out", out}, "--a is given 2 times; give it once"},
            {{"step", "--kind", "amplitude", "--from", "0", "--to", "40", "--pre", "1e300", "--out", out},
             "--pre, --post and --repeats: the run would last 1e+300 s, longer than a week"},
            {{"modulate", "--profile", "amplitude", "--duration", "1e9", "--out", out}, "--duration: the run would last 1e+09 s"},
            {{"track", "--controller", "pi", "--gains", "50,100", "--reference", "step:to=0.3", "--duration", "1e300", "--out", out},
             "--duration: give a tracking time greater than 0 s and at most 604800 s"},
            {{"tune", "--model", "m.json", "--duration", "1e9"}, "--duration: 1e+09 s is longer than the 3600 s"},
            {{"step", "--rig", "ft300:/dev/null", "--kind", "amplitude", "--from", "0", "--to", "40", "--out", out},
             "--rig: a step test drives the tail: add servo:PORT"},
            {{"sweep", "--rig", "ft300:/dev/null", "--plan", "adaptive", "--out", out}, "--rig: a sweep drives the tail"},
            {{"fit", "--in", "a.csv", "--in", "b.csv", "--target", "forward_N", "--json", "o.json"}, "--in is given 2 times"},
            // An empty value names nothing (before: Qt's own line on stderr, then exit 1).
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", ""}, "--out: the value is empty"},
            {{"record", "--a", "", "--f", "1", "--duration", "1", "--out", out}, "--a: the value is empty"},
            {{"sweep", "--plan=", "--out", out}, "--plan: the value is empty"},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + " -> " + QString::number(r.code) + ": " + r.err));
            QVERIFY2(r.err.contains(c.says), qPrintable(r.err));
            QVERIFY2(!QFileInfo::exists(dir.filePath("new")), qPrintable(c.args.join(' ')));
        }
    }
};

QTEST_GUILESS_MAIN(TestSweepCli)
#include "tst_sweep_cli.moc"
