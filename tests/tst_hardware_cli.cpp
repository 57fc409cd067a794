// `finlab record` and `finlab probe` on the hardware rig, end to end: the real binary talks to a
// simulated FT300 (and servo firmware) running on pseudo-terminals in this test process.
#include "support/finlab_process.h"
#include <QElapsedTimer>
#include <QLockFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <csignal>
#include <numbers>
#include <thread>

#include "fake_ft300.h"
#include "fake_servo_firmware.h"
#include "devices/ur5_tow.h"
#include "io/csv_table.h"
#include "support/ur5_recorder.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
quint64 printed(const QString& out, const char* what)
{
    const auto m = QRegularExpression(QString("([0-9]+) %1").arg(what)).match(out);
    return m.hasMatch() ? m.captured(1).toULongLong() : ~0ull;
}

// `finlab record` flapping a = 20 deg at 1 Hz on the two fakes, after a 0.2 s tare unless
// `extra` gives its own.
QStringList recordFlapping(const FakeFt300& fake, const FakeServoFirmware& fw, const QString& duration_s,
                           const QString& csv, const QStringList& extra = {})
{
    QStringList args{"record", "--rig", QString("ft300:%1,servo:%2").arg(fake.portPath(), fw.portPath()), "--a", "20",
                     "--f", "1", "--duration", duration_s, "--out", csv};
    if (!extra.contains("--tare"))
        args << "--tare" << "0.2";
    return args + extra;
}

const char* const kWrenchColumns[6] = {"fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"};

// Half a second into a tare (50 good frames), the FT300's cable is pulled for a second, then put
// back. True if the tail stayed centred meanwhile (no flap command reached the firmware).
bool pullTheCableInTheTare(FakeFt300& fake, const FakeServoFirmware& fw)
{
    for (int i = 0; i < 1000 && fake.goodFrameCount() < 50; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    fake.vanish();
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    const bool centred = fw.received().filter(QRegularExpression("^W")).isEmpty();
    fake.reappear();
    return centred;
}
}  // namespace

class TestHardwareCli : public QObject {
    Q_OBJECT
private slots:
    void recordRowsAreTheGoodFramesSent()
    {
        FakeFt300Options o;
        o.fault_every = 7;  // corrupted CRCs, garbage, split frames, 20 4E in payloads
        FakeFt300 fake(o);
        QString e;
        QVERIFY2(fake.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("x.csv");
        const Run r = runFinlab({"record", "--rig", "ft300:" + fake.portPath(), "--duration", "2", "--tare", "0", "--out", csv});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("recorded 200 samples"), qPrintable(r.out));

        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(200));
        const std::vector<RawWrench> sent = fake.goodFrames();
        QVERIFY(sent.size() >= 200);
        for (int c = 0; c < 6; ++c) {
            const auto& col = t.values(kWrenchColumns[c]);
            for (std::size_t i = 0; i < 200; ++i) {
                const long raw = std::lround(col[i] * channelScale(c));
                if (raw != sent[i][c])
                    QFAIL(qPrintable(QString("row %1 %2: %3 in the CSV, %4 sent").arg(i).arg(kWrenchColumns[c]).arg(raw).arg(sent[i][c])));
            }
        }
        // Time runs on the 10 ms frame clock.
        QCOMPARE(t.values("t_s")[0], 0.0);
        QVERIFY(t.values("t_s")[199] >= 1.99 - 1e-9);
        QCOMPARE(t.meta.value("rig").contains("hardware"), true);
        QVERIFY(t.meta.value("rig").contains("FTS-3.0.2"));

        // The health line counts what the parser threw away; the faults up to frame 200 were sent.
        QVERIFY(fake.faultsSent() >= 28);
        QVERIFY2(printed(r.out, "frames,") >= 200, qPrintable(r.out));
        QVERIFY2(printed(r.out, "CRC errors") >= 14, qPrintable(r.out));  // >= 7 corrupted + 7 garbage runs
        QVERIFY2(printed(r.out, "resyncs") >= 7 * 16, qPrintable(r.out));
        QCOMPARE(fake.jams(), 1);  // the stream was stopped on the way out
    }

    void recordDrivesTheTailWithAServo()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("servo.csv");
        const Run r = runFinlab({"record", "--rig", QString("ft300:%1,servo:%2").arg(fake.portPath(), fw.portPath()), "--a", "30",
                                 "--b", "5", "--f", "1", "--duration", "1", "--tare", "0.5", "--out", csv});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        const QStringList commands = fw.received().filter(QRegularExpression("^[^?]"));
        QCOMPARE(commands, (QStringList{"V", "T 1000", "S", "S", "W 30 5 1", "S"}));  // centred for the tare and at the end
        QCOMPARE(fw.a(), 0.0);
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(100));
        QCOMPARE(t.values("a_deg").back(), 30.0);
        QCOMPARE(t.values("b_deg").back(), 5.0);
        // theta is the host's mirror of the firmware's oscillator: b + a sin(2 pi f t) from the
        // first frame after the command (rows read during the tare may still show it centred).
        const auto& time = t.values("t_s");
        const auto& theta = t.values("theta_deg");
        const auto& a = t.values("a_deg");
        std::size_t first = 0;
        while (first < t.rows() && a[first] != 30.0) {
            QCOMPARE(theta[first], 0.0);
            ++first;
        }
        QVERIFY(first < 5);
        // The oscillator starts when the command is sent; the first frame after it can come a
        // few slots later on a loaded machine (theta 8.76 at the first row once): its start is
        // read off the first row (less than an eighth of a cycle in, where asin is the phase),
        // and must be a whole number of 10 ms slots before it, after the row before it.
        QVERIFY2(theta[first] >= 5.0 && theta[first] < 5.0 + 30.0 * std::sin(std::numbers::pi / 4),
                 qPrintable(QString::number(theta[first])));
        const double start = time[first] - std::asin((theta[first] - 5.0) / 30.0) / (2 * std::numbers::pi);
        const double slot_count = (time[first] - start) / 0.01;
        QVERIFY2(std::abs(slot_count - std::round(slot_count)) < 1e-6, qPrintable(QString::number(slot_count, 'g', 10)));
        QVERIFY(first == 0 || start >= time[first - 1] - 1e-9);
        for (std::size_t i = first; i < t.rows(); i += 7) {
            const double expected = 5.0 + 30.0 * std::sin(2 * std::numbers::pi * (time[i] - start));
            QVERIFY2(std::abs(theta[i] - expected) < 1e-6, qPrintable(QString("row %1: %2 vs %3").arg(i).arg(theta[i]).arg(expected)));
        }
    }

    // `record --tow` on the hardware rig: the UR5 gets the tow program once the tail flaps (after
    // the tare), held for the recording's length, and the stop program when the rig closes.
    void recordTowsTheRigWithTheUr5()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        RecordingServer ur5;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("towed.csv");
        const QString rig = QString("ft300:%1,servo:%2,ur5:127.0.0.1:%3").arg(fake.portPath(), fw.portPath()).arg(ur5.port());
        const Run r = runFinlab({"record", "--rig", rig, "--a", "20", "--f", "1", "--duration", "2", "--tare", "0.2", "--tow",
                                 "0.05", "--out", csv});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("towed at 0.05 m/s for 2 s (0.100 m)"), qPrintable(r.out));
        QElapsedTimer wait;
        wait.start();
        while (!ur5.closed() && wait.elapsed() < 5000)
            QThread::msleep(10);
        QCOMPARE(QString::fromUtf8(ur5.received()), Ur5Tow::towProgram({0.05, 0, 0}, 0.5, 2) + Ur5Tow::stopProgram(0.5));
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(200));
        QVERIFY2(t.meta.value("parameters").contains("\"tow_x_m_s\":0.05"), qPrintable(t.meta.value("parameters")));
        QCOMPARE(fw.a(), 0.0);  // the tail centred at the end
    }

    // A tow refused after the tare (the UR5 hung up): nothing was recorded, so `record` leaves
    // no file of its own behind, an empty file given to it stays empty, and the tail is centred.
    void aTowRefusedAfterTheTareLeavesTheFileAsItWas()
    {
        QTemporaryDir dir;
        const QString given = dir.filePath("given.csv");
        QFile empty(given);
        QVERIFY(empty.open(QIODevice::WriteOnly));
        empty.close();
        for (const QString& csv : {dir.filePath("new.csv"), given}) {
            FakeFt300 fake;
            FakeServoFirmware fw;
            RecordingServer ur5(RecordingServer::HangUp);
            QString e;
            QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
            const QString rig =
                QString("ft300:%1,servo:%2,ur5:127.0.0.1:%3").arg(fake.portPath(), fw.portPath()).arg(ur5.port());
            // A tare of 1 s: the UR5 link has long seen the hang-up when the tow is sent.
            const Run r = runFinlab({"record", "--rig", rig, "--a", "20", "--f", "1", "--duration", "2", "--tare", "1",
                                     "--tow", "0.05", "--out", csv});
            QCOMPARE(r.code, 1);
            QCOMPARE(QFileInfo::exists(csv), csv == given);
            QCOMPARE(QFileInfo(given).size(), 0);
            QVERIFY2(r.err.startsWith("finlab record: UR5 at 127.0.0.1:" + QString::number(ur5.port())), qPrintable(r.err));
            QVERIFY2(r.err.trimmed().endsWith("; nothing was recorded"), qPrintable(r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
            QVERIFY(!QFileInfo::exists(csv + ".lock"));
            QCOMPARE(fw.a(), 0.0);
        }
    }

    void lostSensorEndsTheRecordingKeepingTheRows()
    {
        FakeFt300Options o;
        o.vanish_after = 150;
        FakeFt300 fake(o);
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("lost.csv");
        const Run r = runFinlab(recordFlapping(fake, fw, "5", csv));
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("FT300 on " + fake.portPath() + " lost: no frame for 200 ms"), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        // Every frame after the tare is in the file; the tail was centred.
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(150 - 21));  // the tare took t0 .. t0 + 0.2 s: 21 frames
        QVERIFY2(r.err.contains("129 samples kept in " + csv), qPrintable(r.err));
        QCOMPARE(fw.received().filter(QRegularExpression("^[^?]")).back(), QStringLiteral("S"));
        QCOMPARE(fw.a(), 0.0);
    }

    void rideOutKeepsRecordingThroughALostSensor()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("rode.csv");
        QProcess p;
        p.start(FINLAB_BIN, recordFlapping(fake, fw, "3", csv, {"--ride-out", "20"}));
        QVERIFY(p.waitForStarted());
        // The cable is pulled a second into the recording; put back a second later.
        for (int i = 0; i < 1000 && fake.goodFrameCount() < 150; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        QElapsedTimer wall;
        wall.start();
        fake.vanish();
        std::this_thread::sleep_for(std::chrono::milliseconds(1000));
        const QStringList before = fw.received().filter(QRegularExpression("^[^?]"));
        QCOMPARE(before.back(), QStringLiteral("S"));  // the tail was stopped while the sensor was out
        QCOMPARE(fw.a(), 0.0);
        const double out_for_s = wall.elapsed() / 1000.0;
        fake.reappear();
        QVERIFY(p.waitForFinished(30000));
        const double finished_after_s = wall.elapsed() / 1000.0;
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(p.exitCode() == 0, qPrintable(err));
        QVERIFY2(err.contains("lost: no frame for 200 ms; reconnecting; waiting up to 20 s"), qPrintable(err));
        QVERIFY2(err.contains("samples flow again; recording on"), qPrintable(err));
        // Flapping again after the outage, then centred at the end.
        const QStringList lines = fw.received().filter(QRegularExpression("^[^?]"));
        QVERIFY2(lines.mid(before.size()).filter(QRegularExpression("^W 20")).size() == 1, qPrintable(lines.join(" | ")));
        QCOMPARE(lines.back(), QStringLiteral("S"));
        // All 300 samples, some before the outage, the rest after. The cycle means start again
        // after it (none averages across the outage): the first row with none after rows with
        // one is the first sample after the outage.
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(300));
        const auto& cycle = t.values("forward_cycle_N");
        std::size_t after = 1;
        while (after < cycle.size() && !(std::isnan(cycle[after]) && !std::isnan(cycle[after - 1])))
            ++after;
        QVERIFY(after < cycle.size());
        QVERIFY2(err.contains(QString("(%1 samples so far)").arg(after)), qPrintable(err));
        QVERIFY(!std::isnan(cycle.back()));
        // The CSV's time shows the outage: the first row after it is as far on as the sensor was
        // away (the hardware rig's slot clock skips the slots of the outage).
        const auto& ts = t.values("t_s");
        const double jump_s = ts[after] - ts[after - 1];
        QVERIFY2(jump_s > out_for_s - 0.05 && jump_s < finished_after_s,
                 qPrintable(QString("t_s jumped %1 s over an outage of %2-%3 s").arg(jump_s).arg(out_for_s).arg(finished_after_s)));
        // The summary says how long: the slots the time skipped.
        const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
        const QString said = QString("sensor lost 1 time(s) for %1 s").arg(jump_s - 0.01, 0, 'f', 2);
        QVERIFY2(out.contains(said), qPrintable(out + " / " + said));
    }

    // With --ride-out a cable pulled during the tare is waited out too: the tare is taken again
    // from its start once frames return, and the recording then runs as asked.
    void rideOutWaitsOutALostSensorDuringTheTare()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("tare.csv");
        QProcess p;
        p.start(FINLAB_BIN, recordFlapping(fake, fw, "1", csv, {"--tare", "1.5", "--ride-out", "20"}));
        QVERIFY(p.waitForStarted());
        QVERIFY(pullTheCableInTheTare(fake, fw));
        QVERIFY(p.waitForFinished(30000));
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(p.exitCode() == 0, qPrintable(err));
        QVERIFY2(err.contains(QRegularExpression("finlab record: FT300 on \\S+: .*; waiting up to 20 s for it to return \\(during the tare\\)")),
                 qPrintable(err));
        QVERIFY2(err.contains("samples flow again; taring again"), qPrintable(err));
        qInfo("%s", qPrintable(err.trimmed()));
        // Flapped once, after the second tare, and centred at the end; every row recorded.
        const QStringList lines = fw.received().filter(QRegularExpression("^[^?]"));
        QVERIFY2(lines.filter(QRegularExpression("^W 20")).size() == 1, qPrintable(lines.join(" | ")));
        QCOMPARE(lines.back(), QStringLiteral("S"));
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(100));
        QVERIFY2(t.meta.value("tare_offsets").endsWith("(Fx Fy Fz N, Mx My Mz N*m)"), qPrintable(t.meta.value("tare_offsets")));
    }

    // `finlab sweep` on the hardware rig waits a pulled cable out in its tare (and tares again)
    // and in a test (which it runs again), saying so, and ends with every test.
    void sweepWaitsOutALostSensorInTheTareAndInATest()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        QFile plan(dir.filePath("one.json"));  // one test of about 2.3 s
        QVERIFY(plan.open(QIODevice::WriteOnly));
        plan.write(R"({"name": "one", "a_deg": {"from": 20, "to": 20, "step": 10}, "b_deg": {"from": 0, "to": 0, "step": 10},
            "f_Hz": {"from": 2, "to": 2, "step": 0.2}, "cycles_per_test": 2, "settling_cycles": 2, "min_settling_s": 1})");
        plan.close();
        const QString out = dir.filePath("sweep");
        QProcess p;
        p.start(FINLAB_BIN, {"sweep", "--rig", QString("ft300:%1,servo:%2").arg(fake.portPath(), fw.portPath()), "--plan",
                             plan.fileName(), "--out", out, "--tare", "1.5"});
        QVERIFY(p.waitForStarted());
        auto pullFor = [&](int ms) {
            fake.vanish();
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
            fake.reappear();
        };
        auto flaps = [&] { return fw.received().filter(QRegularExpression("^W 20")).size(); };
        QVERIFY(pullTheCableInTheTare(fake, fw));
        for (int i = 0; i < 1000 && flaps() == 0; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::this_thread::sleep_for(std::chrono::milliseconds(500));  // into the test
        pullFor(1000);
        QVERIFY(p.waitForFinished(30000));
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(p.exitCode() == 0, qPrintable(err));
        qInfo("%s", qPrintable(err.trimmed()));
        const QRegularExpression lost_in_tare(
            "finlab sweep: FT300 on \\S+.*; waiting up to 120 s for it to return \\(during the tare\\)\n"
            "finlab sweep: samples flow again; taring again\n");
        const QRegularExpression lost_in_test(
            "finlab sweep: FT300 on \\S+.*; waiting up to 120 s for it to return; the test in progress will be run "
            "again\n"
            "finlab sweep: samples flow again; running the interrupted test again\n");
        QVERIFY2(err.contains(lost_in_tare) && err.contains(lost_in_test), qPrintable(err));
        // Stopped at the pull, flapped again for the test run again, centred at the end.
        const QStringList lines = fw.received().filter(QRegularExpression("^[^?]"));
        QVERIFY2(lines.filter(QRegularExpression("^W 20")).size() == 2, qPrintable(lines.join(" | ")));
        QCOMPARE(lines.back(), QStringLiteral("S"));
        CsvTable results;
        QVERIFY2(CsvTable::read(out + "/results.csv", &results, &e), qPrintable(e));
        QCOMPARE(results.rows(), std::size_t(1));
        QVERIFY(QFile::exists(out + "/summary.json"));
    }

    // `finlab step` waits a cable pulled during its tare out too (before anything is measured),
    // tares again, and then runs the step as asked.
    void stepWaitsOutALostSensorDuringItsTare()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString out = dir.filePath("step");
        QProcess p;
        p.start(FINLAB_BIN, {"step", "--rig", QString("ft300:%1,servo:%2").arg(fake.portPath(), fw.portPath()), "--kind",
                             "amplitude", "--from", "20", "--to", "30", "--f", "2", "--pre", "0.5", "--post", "0.5",
                             "--tare", "1.5", "--out", out});
        QVERIFY(p.waitForStarted());
        QVERIFY(pullTheCableInTheTare(fake, fw));
        QVERIFY(p.waitForFinished(30000));
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(p.exitCode() == 0, qPrintable(err));
        QVERIFY2(err.contains(QRegularExpression("finlab step: FT300 on \\S+.*; waiting up to 120 s for it to return "
                                                 "\\(during the tare\\)\n"
                                                 "finlab step: samples flow again; taring again\n")),
                 qPrintable(err));
        // The step's two levels reached the firmware after the second tare; centred at the end.
        const QStringList lines = fw.received().filter(QRegularExpression("^[^?]"));
        QVERIFY2(!lines.filter(QRegularExpression("^W 20")).isEmpty() && !lines.filter(QRegularExpression("^W 30")).isEmpty(),
                 qPrintable(lines.join(" | ")));
        QCOMPARE(lines.back(), QStringLiteral("S"));
        CsvTable t;
        QVERIFY2(CsvTable::read(out + "/samples.csv", &t, &e), qPrintable(e));
        QCOMPARE(t.rows(), std::size_t(100));  // 0.5 s + 0.5 s at 100 Hz
    }

    // Ctrl-C in a command's tare, while it waits for a pulled cable or while it tares: it ends
    // at once, says it was interrupted before anything was recorded (not that the rig failed),
    // writes no samples file and never flaps the tail. `finlab step` (whose job tares) and
    // `finlab record` (whose CommandRig tares, riding outages out or not) take the paths there are.
    // A recording holds its file's lock (FILE.csv.lock, with its process id) from its claim to
    // its end. During its tare, when the file it claimed is still empty, a second record into
    // the file is refused naming the first; the lock is still there once the first records, and
    // gone at its end, the first recording whole.
    void aRecordingHoldsItsFileUntilItEnds()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("held.csv");
        QProcess first;
        first.start(FINLAB_BIN, recordFlapping(fake, fw, "2", csv, {"--tare", "2"}));
        QVERIFY(first.waitForStarted());
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(csv + ".lock"), 5000);
        QCOMPARE(QFileInfo(csv).size(), 0);  // claimed, taring
        QLockFile held(csv + ".lock");
        qint64 pid = 0;
        QString host, app;
        QVERIFY(held.getLockInfo(&pid, &host, &app));
        QCOMPARE(pid, first.processId());
        const Run second = runFinlab({"record", "--a", "30", "--f", "1", "--duration", "1", "--out", csv});
        QCOMPARE(second.code, 2);
        QVERIFY2(second.err.contains(QString("is being recorded by another finlab (process %1 on ").arg(pid)),
                 qPrintable(second.err));
        QCOMPARE(QFileInfo(csv).size(), 0);
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo(csv).size() > 0, 10000);  // tared: the header is written
        QVERIFY(QFileInfo::exists(csv + ".lock"));
        QVERIFY(first.waitForFinished(20000));
        QVERIFY2(first.exitCode() == 0, first.readAllStandardError().constData());
        QVERIFY(!QFileInfo::exists(csv + ".lock"));
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QVERIFY2(t.rows() >= 190 && t.rows() <= 210, qPrintable(QString::number(t.rows())));  // 2 s at 100 Hz
    }

    void interruptedInTheTareRecordsNothing_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<bool>("pulled");
        QTest::newRow("step, waiting for the cable") << "step" << true;
        QTest::newRow("step, taring") << "step" << false;
        QTest::newRow("record --ride-out, waiting for the cable") << "record" << true;
        QTest::newRow("record --ride-out, taring") << "record" << false;
        QTest::newRow("record, taring") << "record-plain" << false;
    }
    void interruptedInTheTareRecordsNothing()
    {
        QFETCH(QString, command);
        QFETCH(bool, pulled);
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        const QString samples = command == "step" ? out + "/samples.csv" : out;
        const QStringList ride_out = command == "record" ? QStringList{"--ride-out", "120"} : QStringList{};
        QProcess p;
        if (command == "step")  // a 30 s tare: far longer than the test waits
            p.start(FINLAB_BIN, {"step", "--rig", QString("ft300:%1,servo:%2").arg(fake.portPath(), fw.portPath()), "--kind",
                                 "amplitude", "--from", "20", "--to", "30", "--f", "2", "--pre", "0.5", "--post", "0.5",
                                 "--tare", "30", "--out", out});
        else
            p.start(FINLAB_BIN, recordFlapping(fake, fw, "1", out, QStringList{"--tare", "30"} + ride_out));
        QVERIFY(p.waitForStarted());
        for (int i = 0; i < 1000 && fake.goodFrameCount() < 50; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        QByteArray err;
        if (pulled) {
            fake.vanish();
            for (int i = 0; i < 100 && !err.contains("waiting up to 120 s"); ++i) {
                p.waitForReadyRead(100);
                err += p.readAllStandardError();
            }
            QVERIFY2(err.contains("(during the tare)"), err.constData());
        }
        QElapsedTimer clock;
        clock.start();
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(10000));
        QVERIFY2(clock.elapsed() < 5000, qPrintable(QString::number(clock.elapsed())));  // not the wait, nor the tare
        err += p.readAllStandardError();
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 1, err.constData());
        const QByteArray said = "finlab " + command.section('-', 0, 0).toUtf8() +
                                ": interrupted during the tare; nothing was recorded and the tail is centred\n";
        QVERIFY2(err.endsWith(said), err.constData());
        QVERIFY2(!err.contains("stopped"), err.constData());
        QVERIFY(!QFile::exists(samples));
        const QStringList lines = fw.received().filter(QRegularExpression("^[^?]"));
        QVERIFY2(lines.filter(QRegularExpression("^W")).isEmpty(), qPrintable(lines.join(" | ")));
        if (pulled)
            fake.reappear();
    }

    void silentServoLinkEndsTheRecordingWithTheTailStopped()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fake.open(&e) && fw.open(&e), qPrintable(e));
        QTemporaryDir dir;
        const QString csv = dir.filePath("silent.csv");
        QProcess p;
        p.start(FINLAB_BIN, recordFlapping(fake, fw, "30", csv));
        QVERIFY(p.waitForStarted());
        for (int i = 0; i < 1000 && fw.a() != 20.0; ++i)  // flapping
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        QCOMPARE(fw.a(), 20.0);
        fw.setSilent(true);  // it still hears the host, answers nothing
        QVERIFY(p.waitForFinished(20000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(err.contains("the servo link on " + fw.portPath() + " stopped answering (no line for 1000 ms): tail commanded to stop"),
                 qPrintable(err));
        QVERIFY2(err.contains("samples kept in " + csv), qPrintable(err));
        // The stop reached the firmware though it did not answer; every row up to it was kept.
        QCOMPARE(fw.received().filter(QRegularExpression("^[^?]")).mid(4, 2), (QStringList{"W 20 0 1", "S"}));
        QCOMPARE(fw.a(), 0.0);
        CsvTable t;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QVERIFY(t.rows() > 50);
        QVERIFY2(err.contains(QString("(%1 samples kept").arg(t.rows())), qPrintable(err));
    }

    void probeAlsoAsksTheServoFirmware()
    {
        FakeFt300 fake;
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fake.open(&e) && fw.open(&e));
        const Run r = runFinlab({"probe", "--rig", QString("ft300:%1,servo:%2").arg(fake.portPath(), fw.portPath())});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QString("servo firmware on %1: %2").arg(fw.portPath(), FakeServoFirmware::kVersion)), qPrintable(r.out));
    }

    void recordFailsWhenNothingAnswers()
    {
        FakeFt300 fake;
        QString e;
        QVERIFY(fake.open(&e));
        fake.vanish();
        QTemporaryDir dir;
        const Run r = runFinlab({"record", "--rig", "ft300:" + fake.portPath(), "--duration", "1", "--out", dir.filePath("x.csv")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no FT300 answers on " + fake.portPath()), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);
    }

    void probePrintsTheIdentity()
    {
        FakeFt300 fake;
        QString e;
        QVERIFY(fake.open(&e));
        const Run r = runFinlab({"probe", "--rig", "ft300:" + fake.portPath()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("firmware: FTS-3.0.2"), qPrintable(r.out));
        QVERIFY2(r.out.contains("serial number: FTS-1234"), qPrintable(r.out));
        QVERIFY2(r.out.contains("production year: 2019"), qPrintable(r.out));
        QCOMPARE(fake.streamStarts(), 0);  // probing does not stream
    }

    void probeOfAStreamingSensorStopsItFirst()
    {
        FakeFt300Options o;
        o.start_streaming = true;
        FakeFt300 fake(o);
        QString e;
        QVERIFY(fake.open(&e));
        const Run r = runFinlab({"probe", "--rig", "ft300:" + fake.portPath()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("firmware: FTS-3.0.2"));
        QCOMPARE(fake.jams(), 1);
    }

    void probeOfNothingExitsOne()
    {
        FakeFt300 fake;
        QString e;
        QVERIFY(fake.open(&e));
        fake.vanish();
        Run r = runFinlab({"probe", "--rig", "ft300:" + fake.portPath()});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.startsWith("finlab probe: no FT300 answers on " + fake.portPath()), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        r = runFinlab({"probe", "--rig", "ft300:/dev/finlab-no-such-port"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("cannot open /dev/finlab-no-such-port"), qPrintable(r.err));
        r = runFinlab({"probe"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--rig"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestHardwareCli)
#include "tst_hardware_cli.moc"
