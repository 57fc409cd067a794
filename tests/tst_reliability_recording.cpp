// Long recordings with the real `finlab record`: killed with SIGKILL in the middle, the samples
// CSV reads up to its last flushed row and those rows are the recorded ones; run for hours of
// (virtual) tank time, the recorder's resident memory stays flat: nothing keeps the samples.
#include "support/finlab_process.h"
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <unistd.h>

#include "io/csv_table.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
// Resident set of a process in kB (/proc/PID/statm, second field, in pages); -1 once it is gone.
long residentKb(qint64 pid)
{
    QFile f(QStringLiteral("/proc/%1/statm").arg(pid));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    const QList<QByteArray> fields = f.readAll().split(' ');
    if (fields.size() < 2)
        return -1;
    return fields[1].toLong() * (sysconf(_SC_PAGESIZE) / 1024);
}

void pause(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

QStringList recordArgs(const QString& out, double duration_s)
{
    return {"record", "--rig", "sim", "--seed", "5", "--a", "30", "--b", "5", "--f", "1.2", "--tare", "1",
            "--duration", QString::number(duration_s, 'g', 12), "--out", out};
}
}  // namespace

class TestReliabilityRecording : public QObject {
    Q_OBJECT
private slots:
    void aKilledRecordingReadsUpToItsLastFlushedSample()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("killed.csv");
        QProcess p;
        p.start(FINLAB_BIN, recordArgs(path, 36000));  // ten hours: far more than it gets to write
        QVERIFY(p.waitForStarted());
        // Kill it in the middle of writing, once a few thousand rows are out.
        while (QFileInfo(path).size() < 1500000 && p.state() == QProcess::Running)
            pause(5);
        QCOMPARE(p.state(), QProcess::Running);
        p.kill();  // SIGKILL: no handler, no flush, no close
        QVERIFY(p.waitForFinished());
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);

        CsvTable killed;
        QString e;
        QVERIFY2(CsvTable::read(path, &killed, &e), qPrintable(e));
        const std::size_t n = killed.rows();
        qInfo("killed after %zu rows (%lld bytes on disk); torn last line: %s", n,
              static_cast<long long>(QFileInfo(path).size()), killed.torn_last_line ? "yes" : "no");
        QVERIFY(n > 5000);
        // The metadata and the whole rows are there: t_s in steps of 10 ms, the commanded waveform.
        QVERIFY(killed.meta.value("software").startsWith("FinLab "));
        QCOMPARE(killed.meta.value("seed"), QStringLiteral("5"));
        const auto& t = killed.values("t_s");
        QCOMPARE(t.front(), 0.0);
        for (std::size_t i = 1; i < n; ++i)
            QVERIFY2(std::abs(t[i] - t[i - 1] - 0.01) < 1e-9, qPrintable(QString("row %1: t_s %2 after %3").arg(i).arg(t[i]).arg(t[i - 1])));
        QCOMPARE(killed.values("a_deg").back(), 30.0);

        // The rows are the recorded ones: a recording of exactly that length from the same seed
        // writes the same numbers, cell for cell.
        const QString clean_path = dir.filePath("clean.csv");
        const Run r = runFinlab(recordArgs(clean_path, static_cast<double>(n) / 100.0));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        CsvTable clean;
        QVERIFY2(CsvTable::read(clean_path, &clean, &e), qPrintable(e));
        QCOMPARE(clean.rows(), n);
        QCOMPARE(clean.columns, killed.columns);
        for (int c = 0; c < clean.columns.size(); ++c)
            for (std::size_t i = 0; i < n; ++i) {
                const double a = killed.data[c][i], b = clean.data[c][i];
                if (!(a == b || (std::isnan(a) && std::isnan(b))))
                    QFAIL(qPrintable(QString("row %1, %2: %3 in the killed file, %4 in the clean one")
                                         .arg(i).arg(clean.columns[c]).arg(a).arg(b)));
            }
    }

    // FINLAB_SOAK_HOURS (default 2) hours of tank time at 100 Hz, written to /dev/null. The
    // full day: FINLAB_SOAK_HOURS=24 tst_reliability_recording soakKeepsMemoryFlat.
    void soakKeepsMemoryFlat()
    {
        const double hours = qEnvironmentVariableIsSet("FINLAB_SOAK_HOURS") ? qEnvironmentVariable("FINLAB_SOAK_HOURS").toDouble() : 2.0;
        QVERIFY(hours > 0.0);
        QProcess p;
        p.start(FINLAB_BIN, recordArgs("/dev/null", hours * 3600.0));
        QVERIFY(p.waitForStarted());
        const qint64 pid = p.processId();
        std::vector<long> rss;
        for (;;) {
            const long kb = residentKb(pid);
            if (p.state() != QProcess::Running || kb < 0)
                break;
            rss.push_back(kb);
            pause(20);
            p.waitForFinished(0);
        }
        QVERIFY(p.state() == QProcess::NotRunning || p.waitForFinished(600000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(out.contains(QStringLiteral("recorded %1 samples").arg(std::llround(hours * 360000.0))), qPrintable(out));
        // The recorder's memory, first third of its run against the last: the same, to within
        // allocator noise (under load, 2.0 MB once appeared late in the run). The recorder that
        // kept each sample grew from 22 to 39 MB over these two hours, some 11 MB between the
        // thirds: 4 MB tells the two apart.
        QVERIFY2(rss.size() >= 15, qPrintable(QString::number(rss.size())));
        const std::size_t third = rss.size() / 3;
        const long early = *std::max_element(rss.begin() + 1, rss.begin() + third);
        const long late = *std::max_element(rss.end() - third, rss.end());
        qInfo("%.0f h recorded: %zu memory readings, resident %ld kB early, %ld kB late (max), %ld kB at the first reading;\n%s",
              hours, rss.size(), early, late, rss.front(), qPrintable(out.trimmed()));
#if defined(__SANITIZE_ADDRESS__)
        // AddressSanitizer keeps freed blocks in its quarantine (up to 256 MB) by design, so the
        // resident memory of a sanitized binary grows whatever the recorder keeps: the flat-memory
        // check belongs to the normal build, which `make test` runs first.
        QSKIP("resident memory is not the recorder's under AddressSanitizer");
#endif
        QVERIFY2(late - early < 4096, qPrintable(QString("grew from %1 to %2 kB").arg(early).arg(late)));
    }
};

QTEST_GUILESS_MAIN(TestReliabilityRecording)
#include "tst_reliability_recording.moc"
