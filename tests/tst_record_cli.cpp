// `finlab record` end to end, as an operator runs it: the real binary, its CSV, its messages.
#include "support/finlab_process.h"
#include <QFileInfo>
#include <QLockFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "io/csv_table.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
double printedForward(const QString& out)
{
    const QRegularExpression re("forward (-?[0-9.]+) N, lateral (-?[0-9.]+) N");
    const auto m = re.match(out);
    return m.hasMatch() ? m.captured(1).toDouble() : NAN;
}
double printedLateral(const QString& out)
{
    const auto m = QRegularExpression("lateral (-?[0-9.]+) N").match(out);
    return m.hasMatch() ? m.captured(1).toDouble() : NAN;
}
}  // namespace

class TestRecordCli : public QObject {
    Q_OBJECT
private slots:
    void recordsThePaperBestRegime()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("best.csv");
        const Run r = runFinlab({"record", "--rig", "sim", "--a", "60", "--b", "0", "--f", "1.4", "--duration", "20", "--out", path});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const double forward = printedForward(r.out);
        QVERIFY2(std::abs(forward - 0.55) < 0.06, qPrintable(r.out));
        QVERIFY2(std::abs(printedLateral(r.out)) < 0.05, qPrintable(r.out));

        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(path, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(2000));  // 20 s at 100 Hz
        const QStringList wanted{"t_s", "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm", "theta_deg", "a_deg",
                                 "b_deg", "f_Hz", "forward_N", "lateral_N", "forward_cycle_N", "lateral_cycle_N"};
        for (const QString& c : wanted)
            QVERIFY2(t.column(c) >= 0, qPrintable(c));
        for (const char* key : {"rig", "fin", "seed", "bar_length_m", "tare_offsets", "software", "parameters"})
            QVERIFY2(t.meta.contains(key), key);
        QCOMPARE(t.values("t_s")[1] - t.values("t_s")[0], 0.01);
        QCOMPARE(t.values("a_deg").back(), 60.0);
        // Cycle means are empty until one whole cycle (1/1.4 s = 72 samples) is in.
        QVERIFY(std::isnan(t.values("forward_cycle_N")[50]));
        QVERIFY(!std::isnan(t.values("forward_cycle_N")[100]));
        // The file's own forward column agrees with what was printed.
        double sum = 0;
        int n = 0;
        const auto& fwd = t.values("forward_N");
        for (std::size_t i = 0; i < t.rows(); ++i) { sum += fwd[i]; ++n; }
        QVERIFY(std::abs(sum / n - forward) < 0.03);
        // fx..mz are as read, before tare: the sensor offset is still in them.
        QVERIFY(std::abs(t.values("fz_N")[0]) > 0.5);
    }

    void lowFrequencyPushesBackwards()
    {
        QTemporaryDir dir;
        const Run r = runFinlab({"record", "--a", "60", "--f", "0.4", "--duration", "20", "--out", dir.filePath("x.csv")});
        QCOMPARE(r.code, 0);
        QVERIFY2(printedForward(r.out) < 0, qPrintable(r.out));
    }

    // --tow on the simulated rig: the same seed with and without a tow differs by the body's
    // drag, -c v^2 = -0.01 N at 0.1 m/s, once the tow is up to speed; the header says so.
    void aTowedRecordingMeasuresTheBodysDrag()
    {
        QTemporaryDir dir;
        const QStringList args{"record", "--rig", "sim", "--seed", "3", "--a", "40", "--f", "1.4", "--duration", "3"};
        const Run still = runFinlab(args + QStringList{"--out", dir.filePath("still.csv")});
        const Run towed = runFinlab(args + QStringList{"--tow", "0.1", "--out", dir.filePath("towed.csv")});
        QVERIFY2(still.code == 0 && towed.code == 0, qPrintable(still.err + towed.err));
        QVERIFY2(towed.out.contains("towed at 0.1 m/s for 3 s (0.300 m)"), qPrintable(towed.out));
        CsvTable a, b;
        QString e;
        QVERIFY2(CsvTable::read(dir.filePath("still.csv"), &a, &e) && CsvTable::read(dir.filePath("towed.csv"), &b, &e), qPrintable(e));
        QCOMPARE(b.rows(), a.rows());
        QVERIFY2(b.meta.value("parameters").contains("\"tow_x_m_s\":0.1"), qPrintable(b.meta.value("parameters")));
        double diff = 0;
        int n = 0;
        for (std::size_t i = 50; i < 290; ++i, ++n)  // up to speed after 0.2 s
            diff += b.values("forward_N")[i] - a.values("forward_N")[i];
        QVERIFY2(std::abs(diff / n - (-0.01)) < 0.002, qPrintable(QString::number(diff / n)));
    }

    void badInputExitsTwoWithAClearLine()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("x.csv");
        struct Case { QStringList args; QString says; };
        const QList<Case> cases = {
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--bogus"}, "bogus"},
            {{"record", "--a", "90", "--f", "1", "--duration", "1", "--out", out}, "a = 90"},
            {{"record", "--a", "30", "--f", "0", "--duration", "1", "--out", out}, "f = 0"},
            {{"record", "--a", "30", "--f", "-2", "--duration", "1", "--out", out}, "f = -2"},
            {{"record", "--a", "x", "--f", "1", "--duration", "1", "--out", out}, "--a: 'x' is not a number"},
            {{"record", "--a", "30", "--f", "1", "--out", out}, "--duration"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1"}, "--out"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--fin", "carbon"}, "carbon"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--rig", "laser:1"}, "laser"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--tow", "0.3"}, "--tow: tow speed 0.3 m/s is above the limit 0.25 m/s"},
            {{"record", "--a", "30", "--f", "1", "--duration", "10", "--out", out, "--tow", "0.05"}, "--tow: a tow at 0.05 m/s for 10 s travels 0.500 m, more than the tank's 0.3048 m"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--tow", "fast"}, "--tow: 'fast' is not a number"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--tow", "0.1,0"}, "--tow: give a speed in m/s"},
            {{"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out, "--tow", "0.1", "--ride-out", "5"}, "--tow and --ride-out"},
            {{"record", "--rig", "ft300:/dev/null", "--duration", "1", "--out", out, "--tow", "0.1"}, "--tow: this rig has no UR5"},
            {{"record", "--rig", "ft300:/dev/null,servo:/dev/null", "--a", "60", "--f", "3", "--speed-limit", "1000", "--duration", "1", "--out", out},
             "--speed-limit: the servo firmware refuses a*f above 84 deg*Hz"},
            // The CSV down the sensor's or the servo's line, by another spelling of the port too.
            {{"record", "--rig", "ft300:" + dir.filePath("ttyUSB0"), "--duration", "1", "--out", dir.path() + "/./ttyUSB0"},
             "--out: " + dir.path() + "/./ttyUSB0 is the serial port of the FT300 (--rig)"},
            {{"record", "--rig", "ft300:" + dir.filePath("ttyUSB0") + ",servo:" + dir.filePath("ttyACM0"), "--a", "30", "--f", "1",
              "--duration", "1", "--out", dir.filePath("ttyACM0")},
             "is the serial port of the servo link (--rig)"},
            {{"nonsense"}, "unknown command"},
        };
        for (const Case& c : cases) {
            const Run r = runFinlab(c.args);
            QVERIFY2(r.code == 2, qPrintable(c.args.join(' ') + " -> " + QString::number(r.code)));
            QVERIFY2(r.err.contains(c.says), qPrintable(r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);  // one line
        }
        QVERIFY(!QFile::exists(out));
    }

    // A folder that cannot be made (not even by root: /proc) is named, before the rig is opened;
    // a file that cannot be created in an existing folder too.
    void unwritableOutputFailsCleanly()
    {
        Run r = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", "/proc/finlab-none/x.csv"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("--out: cannot create the folder /proc/finlab-none"), qPrintable(r.err));
        QVERIFY2(!r.err.contains("tare"), qPrintable(r.err));
        r = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", "/proc/x.csv"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("--out: /proc/x.csv: cannot create") && !r.err.contains("tare"), qPrintable(r.err));
    }

    // --out in folders that do not exist yet: they are made, as the other commands make theirs;
    // an existing file is not written over, an empty one is; a folder as --out is refused up
    // front, and bad input in a new folder leaves no folder behind.
    void theOutputsFolderIsMade()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("tank-a/2026-12-14/run1.csv");
        const Run r = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(out));
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(out, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(100));  // 1 s at 100 Hz
        // The same --out again is refused up front, the first recording byte for byte as it was.
        QFile first(out);
        QVERIFY(first.open(QIODevice::ReadOnly));
        const QByteArray before = first.readAll();
        first.close();
        const Run again = runFinlab({"record", "--a", "40", "--f", "1", "--duration", "2", "--out", out});
        QCOMPARE(again.code, 2);
        QVERIFY2(again.err.contains("--out: " + out + " exists") && again.err.trimmed().count('\n') == 0, qPrintable(again.err));
        QVERIFY(first.open(QIODevice::ReadOnly));
        QCOMPARE(first.readAll(), before);
        first.close();

        const QString empty = dir.filePath("empty.csv");
        QFile touch(empty);
        QVERIFY(touch.open(QIODevice::WriteOnly));
        touch.close();
        QCOMPARE(runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", empty}).code, 0);
        QVERIFY(QFileInfo(empty).size() > 0);
        for (const QString& folder : {dir.path(), dir.filePath("tank-a") + "/", dir.filePath("later") + "/"}) {
            const Run r2 = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", folder});
            QCOMPARE(r2.code, 2);
            QVERIFY2(r2.err.contains("is a folder"), qPrintable(r2.err));
        }
        QVERIFY(!QFileInfo::exists(dir.filePath("later")));
        const Run bad = runFinlab({"record", "--a", "90", "--f", "1", "--duration", "1", "--out", dir.filePath("new/x.csv")});
        QCOMPARE(bad.code, 2);
        QVERIFY(!QFileInfo::exists(dir.filePath("new")));
    }

    // A second record into the file a first one has claimed (empty while the first tares) is
    // refused, naming the process that records it; the lock goes with the run.
    void aFileBeingRecordedIsNotRecordedTwice()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("run.csv");
        QFile claim(out);
        QVERIFY(claim.open(QIODevice::WriteOnly));  // the first run's claim, still empty
        claim.close();
        QLockFile first(out + ".lock");  // as the first run holds it
        first.setStaleLockTime(0);
        QVERIFY(first.tryLock(0));
        const Run second = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out});
        QCOMPARE(second.code, 2);
        QVERIFY2(second.err.contains("--out: " + out + " is being recorded by another")
                     && second.err.contains(QString("(process %1 on ").arg(QCoreApplication::applicationPid()))
                     && second.err.trimmed().count('\n') == 0,
                 qPrintable(second.err));
        QCOMPARE(QFileInfo(out).size(), 0);
        // Another spelling of the file (a link to it) meets the same lock.
        const QString alias = dir.filePath("alias.csv");
        QVERIFY(QFile::link(out, alias));
        const Run by_link = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", alias});
        QCOMPARE(by_link.code, 2);
        QVERIFY2(by_link.err.contains("is being recorded by another") && by_link.err.contains(out + ".lock"),
                 qPrintable(by_link.err));
        first.unlock();
        // A .lock that is not a recording's is named, not taken for one.
        const QString other = dir.filePath("other.csv");
        QFile foreign(other + ".lock");
        QVERIFY(foreign.open(QIODevice::WriteOnly) && foreign.write("notes\n") > 0);
        foreign.close();
        const Run beside_foreign = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", other});
        QCOMPARE(beside_foreign.code, 2);
        QVERIFY2(beside_foreign.err.contains(other + ".lock exists and is not a recording's lock"), qPrintable(beside_foreign.err));
        QVERIFY(!QFileInfo::exists(other));
        const Run after = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", out});
        QVERIFY2(after.code == 0, qPrintable(after.err));
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(out, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(100));
        QVERIFY(!QFileInfo::exists(out + ".lock"));
    }

    // The window needs a display; without one, one line saying so instead of Qt's abort.
    void theWindowWithoutADisplaySaysSo()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(name);
        p.setProcessEnvironment(env);
        p.start(FINLAB_BIN, QStringList{});
        QVERIFY(p.waitForFinished(20000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 1);
        const QString err = QString::fromUtf8(p.readAllStandardError()).trimmed();
        QVERIFY2(err.startsWith("finlab: no display to open the window on") && !err.contains('\n'), qPrintable(err));
    }

    void helpListsCommandsAndOptions()
    {
        Run r = runFinlab({"--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("record"));
        r = runFinlab({"record", "--help"});
        QCOMPARE(r.code, 0);
        for (const char* opt : {"--rig", "--fin", "--seed", "--a", "--b", "--f", "--duration", "--out"})
            QVERIFY2(r.out.contains(opt), opt);
    }
};

QTEST_GUILESS_MAIN(TestRecordCli)
#include "tst_record_cli.moc"
