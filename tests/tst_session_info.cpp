// Session folders read from their files alone (core/session): kind and status of every kind,
// torn journals, notes, the fin note, the fin table's rows and the report's content.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "experiments/sweep_session.h"
#include "session/fin_comparison.h"
#include "session/fin_note.h"
#include "session/session_info.h"
#include "session/session_report.h"

using namespace finlab;

namespace {
void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
}

QByteArray json(const QJsonObject& o) { return QJsonDocument(o).toJson(); }

TestResult test(quint64 index, double a, double b, double f, double forward)
{
    TestResult r;
    r.index = index;
    r.waveform = {a, b, f};
    r.forward_N = forward;
    r.lateral_N = 0.01 * b;
    r.cycles = 5;
    r.samples = 400;
    return r;
}

// A samples CSV with rows at 100 Hz from t = 0 to `seconds`, the rows after `hole_after_s` (if
// given) 2 s later, as after a tare taken in the middle of a recording.
QByteArray samples(double seconds, double hole_after_s = INFINITY)
{
    QByteArray csv = "# rig: {\"rig\":\"sim\",\"fin\":\"polyester-0.254-small\",\"sample_rate_Hz\":100}\n"
                     "# created: 2026-03-01T10:00:00Z\n# parameters: {\"a_deg\":30}\nt_s,forward_N,lateral_N\n";
    for (int i = 0; i <= int(std::lround(seconds * 100)); ++i)
        csv += QByteArray::number(i / 100.0 + (i / 100.0 > hole_after_s ? 2.0 : 0.0)) + ","
               + QByteArray::number(0.2 + 0.01 * (i % 7)) + ",0\n";
    return csv;
}
}  // namespace

class TestSessionInfo : public QObject {
    Q_OBJECT
private:
    QTemporaryDir tmp_;
    QString sweep_;

    QString makeSweep(const QString& name, const QString& fin, const std::vector<TestResult>& results, bool complete)
    {
        const QString dir = tmp_.filePath(name);
        SweepSession s;
        QString error;
        if (!s.create(dir, {{"fin", fin}, {"rig", QJsonObject{{"rig", "sim"}, {"sample_rate_Hz", 100}}}}, &error))
            qFatal("%s", qPrintable(error));
        for (const TestResult& r : results)
            if (!s.append(r, &error))
                qFatal("%s", qPrintable(error));
        if (complete && !s.writeSummary(analyseSweep(results), &error))
            qFatal("%s", qPrintable(error));
        s.close(&error);
        return dir;
    }

private slots:
    void sweepStatusFollowsItsSummaryAndJournal()
    {
        const std::vector<TestResult> results{test(0, 40, 0, 1.4, 0.30), test(1, 60, 0, 1.4, 0.55), test(2, 60, 0, 1.6, 0.41),
                                              test(3, 40, 0, 1.6, 0.20)};
        sweep_ = makeSweep("sweep", "polyester-1.016-large", results, true);
        SessionInfo info;
        QString error;
        QVERIFY2(readSessionInfo(sweep_, &info, &error), qPrintable(error));
        QCOMPARE(info.kind, SessionKind::Sweep);
        QCOMPARE(info.status, SessionStatus::Complete);
        QCOMPARE(info.tests, qint64(4));
        QCOMPARE(info.fin, QString("polyester-1.016-large"));
        QCOMPARE(info.rig, QString("sim"));
        QVERIFY(info.started.isValid());

        // Killed during a test: no summary, and a torn last line that does not count.
        const QString cut = makeSweep("cut", "acrylic-6.35-small", {results[0], results[1]}, false);
        QFile j(cut + "/journal.jsonl");
        QVERIFY(j.open(QIODevice::Append));
        j.write("{\"index\": 2, \"a_d");
        j.close();
        QVERIFY2(readSessionInfo(cut, &info, &error), qPrintable(error));
        QCOMPARE(info.status, SessionStatus::Interrupted);
        QCOMPARE(info.tests, qint64(2));

        // Stopped before the first test ended: metadata only.
        const QString empty = tmp_.filePath("empty-sweep");
        QDir().mkpath(empty);
        writeFile(empty + "/metadata.json", json({{"plan", QJsonObject{{"name", "x"}}}, {"fin", "polyester-0.508-small"}}));
        QVERIFY2(readSessionInfo(empty, &info, &error), qPrintable(error));
        QCOMPARE(info.kind, SessionKind::Sweep);
        QCOMPARE(info.tests, qint64(0));
        QCOMPARE(info.status, SessionStatus::Interrupted);
    }

    void otherKindsAndTheirStatus()
    {
        SessionInfo info;
        QString error;
        const QString rec = tmp_.filePath("20260301-100000");
        QDir().mkpath(rec);
        writeFile(rec + "/samples.csv", samples(3.0));
        writeFile(rec + "/notes.txt", "cloudy");
        QVERIFY2(readSessionInfo(rec, &info, &error), qPrintable(error));
        QCOMPARE(info.kind, SessionKind::Recording);
        QCOMPARE(info.status, SessionStatus::Complete);
        QCOMPARE(info.duration_s, 3.0);
        QCOMPARE(info.fin, QString("polyester-0.254-small"));
        QCOMPARE(info.notes, QString("cloudy"));
        QCOMPARE(info.started, QDateTime(QDate(2026, 3, 1), QTime(10, 0), Qt::UTC));
        QCOMPARE(info.parameters.value("a_deg").toDouble(), 30.0);
        QVERIFY(writeSessionNotes(rec, "sunny", &error));
        QCOMPARE(readSessionNotes(rec), QString("sunny"));
        // Cut off by a crash mid-line.
        const QString torn = tmp_.filePath("20260301-110000");
        QDir().mkpath(torn);
        writeFile(torn + "/samples.csv", samples(1.0) + "1.01,0.2");
        QVERIFY(readSessionInfo(torn, &info, &error));
        QCOMPARE(info.status, SessionStatus::Interrupted);
        QCOMPARE(info.duration_s, 1.0);

        // Step runs: complete when the samples cover repeats * (pre + post).
        const QJsonObject step{{"command", "step"}, {"fin", "polyester-1.016-large"},
                               {"rig", QJsonObject{{"rig", "sim"}, {"sample_rate_Hz", 100}}},
                               {"parameters", QJsonObject{{"repeats", 2}, {"pre_s", 1.0}, {"post_s", 1.5}}}};
        for (const auto& [name, seconds, status] : {std::tuple{"step-full", 5.0, SessionStatus::Complete},
                                                    std::tuple{"step-cut", 3.2, SessionStatus::Interrupted}}) {
            const QString dir = tmp_.filePath(name);
            QDir().mkpath(dir);
            writeFile(dir + "/metadata.json", json(step));
            writeFile(dir + "/samples.csv", samples(seconds));
            QVERIFY2(readSessionInfo(dir, &info, &error), qPrintable(error));
            QCOMPARE(info.kind, SessionKind::Step);
            QCOMPARE(info.status, status);
        }
        const QString mod = tmp_.filePath("mod");
        QDir().mkpath(mod);
        writeFile(mod + "/metadata.json", json({{"command", "modulate"}, {"parameters", QJsonObject{{"duration_s", 2.0}}}}));
        writeFile(mod + "/samples.csv", samples(2.0));
        QVERIFY(readSessionInfo(mod, &info, &error));
        QCOMPARE(info.kind, SessionKind::Modulated);
        QCOMPARE(info.status, SessionStatus::Complete);

        const QString track = tmp_.filePath("track");
        QDir().mkpath(track);
        writeFile(track + "/metrics.json", json({{"completed", false}, {"rmse_N", 0.05},
                                                 {"rig", QJsonObject{{"rig", "sim"}, {"fin", "polyester-1.016-large"}}}}));
        writeFile(track + "/track.csv", "t_s,reference_N,forward_cycle_N\n0,0.1,0\n0.5,0.2,0.1\n1.5,0.3,0.2\n");
        QVERIFY(readSessionInfo(track, &info, &error));
        QCOMPARE(info.kind, SessionKind::Tracking);
        QCOMPARE(info.status, SessionStatus::Interrupted);
        QCOMPARE(info.duration_s, 1.5);
        QCOMPARE(info.fin, QString("polyester-1.016-large"));

        // Not a session: says so, naming the folder.
        const QString other = tmp_.filePath("photos");
        QDir().mkpath(other);
        QVERIFY(!readSessionInfo(other, &info, &error));
        QVERIFY2(error.startsWith(other + ": not a FinLab session"), qPrintable(error));
        writeFile(other + "/metadata.json", "{\"command\": ");
        QVERIFY(!readSessionInfo(other, &info, &error));
        QVERIFY2(error.contains(other + "/metadata.json") && error.contains("not a JSON object"), qPrintable(error));

        // The listing finds every session, one level down too, and skips what is not one.
        const QString nested = tmp_.filePath("auto/paper_ff_pi");
        QDir().mkpath(nested);
        QVERIFY(QFile::copy(track + "/metrics.json", nested + "/metrics.json"));
        QStringList problems;
        const std::vector<SessionInfo> all = findSessions(tmp_.path(), 2, &problems);
        QStringList names;
        for (const SessionInfo& s : all)
            names << QDir(s.dir).dirName();
        names.sort();
        QCOMPARE(names, QStringList({"20260301-100000", "20260301-110000", "cut", "empty-sweep", "mod", "paper_ff_pi",
                                     "step-cut", "step-full", "sweep", "track"}));
        QCOMPARE(problems.size(), 1);  // photos/metadata.json
    }

    void finNotesRoundTrip()
    {
        FinNote note;
        QString error;
        QVERIFY(FinNote::read(sweep_, &note, &error));
        QVERIFY(note.isEmpty());
        note.swims = false;
        note.note = "too stiff: the body turns with the tail";
        QVERIFY(note.write(sweep_, &error));
        FinNote back;
        QVERIFY(FinNote::read(sweep_, &back, &error));
        QCOMPARE(back.swims, std::optional<bool>(false));
        QCOMPARE(back.note, note.note);
        const QString bad = tmp_.filePath("bad-note");
        QDir().mkpath(bad);
        writeFile(bad + "/fin_note.json", "{\"swims\": \"maybe\"}");
        QVERIFY(!FinNote::read(bad, &back, &error));
        QVERIFY2(error.startsWith(bad + "/fin_note.json: "), qPrintable(error));
    }

    void finTableRowsAreAnalyseSweepsBest()
    {
        std::vector<FinComparisonRow> rows;
        QString error;
        QVERIFY2(buildFinComparison({sweep_, tmp_.filePath("cut")}, &rows, &error), qPrintable(error));
        QCOMPARE(int(rows.size()), 2);
        QCOMPARE(rows[0].best.forward_N, 0.55);
        QCOMPARE(rows[0].best.waveform.a_deg, 60.0);
        QCOMPARE(rows[0].best.waveform.f_hz, 1.4);
        QCOMPARE(rows[0].fin_label, QString("Polyester 1.016 mm, large"));
        QCOMPARE(rows[0].paper_force_N, std::optional<double>(0.551));
        QCOMPARE(rows[0].note.swims, std::optional<bool>(false));
        QVERIFY(rows[0].complete);
        QCOMPARE(rows[1].tests, std::size_t(2));
        QVERIFY(!rows[1].complete);
        QCOMPARE(rows[1].paper_force_N, std::optional<double>(0.1983));
        QVERIFY(!buildFinComparison({tmp_.filePath("track")}, &rows, &error));
        QVERIFY2(error.contains("a tracking session, not a sweep"), qPrintable(error));
        QVERIFY(!buildFinComparison({tmp_.filePath("empty-sweep")}, &rows, &error));
        QVERIFY2(error.contains("no completed test"), qPrintable(error));
    }

    void reportContent()
    {
        SessionInfo info;
        QString error;
        QVERIFY(readSessionInfo(sweep_, &info, &error));
        SessionReport r;
        QVERIFY2(buildSessionReport(info, &r, &error), qPrintable(error));
        QVERIFY(r.title.contains("Polyester 1.016 mm, large"));
        QCOMPARE(r.tables.front().title, QString("Best regime"));
        QCOMPARE(r.tables.front().rows.front(), QStringList({"60.0", "0.0", "1.40", "0.5500", "0.0000", "0.0000", "0.0"}));
        QCOMPARE(r.tables.back().rows.size(), std::size_t(4));
        QCOMPARE(int(r.charts.size()), 1);
        const ChartData& c = r.charts.front();
        QCOMPARE(int(c.series.size()), 2);  // a = 40 and a = 60
        QCOMPARE(c.series[1].x, std::vector<double>({1.4, 1.6}));
        QCOMPARE(c.series[1].y, std::vector<double>({0.55, 0.41}));

        QVERIFY(readSessionInfo(tmp_.filePath("20260301-100000"), &info, &error));
        QVERIFY(buildSessionReport(info, &r, &error));
        QCOMPARE(r.notes, QString("sunny"));
        QCOMPARE(r.charts.front().series.front().label, QString("forward"));
        QCOMPARE(r.charts.front().series.front().x.size(), std::size_t(301));
        QCOMPARE(r.tables.front().rows.front().front(), QString("forward_N"));

        // A tracking run: its metrics, and the reference against the measured force.
        QVERIFY(readSessionInfo(tmp_.filePath("track"), &info, &error));
        QVERIFY2(buildSessionReport(info, &r, &error), qPrintable(error));
        QCOMPARE(r.tables.front().title, QString("Tracking"));
        QVERIFY(std::find(r.tables.front().rows.begin(), r.tables.front().rows.end(), QStringList({"rmse_N", "0.05"}))
                != r.tables.front().rows.end());
        QCOMPARE(r.charts.front().title, QString("Reference and measured force"));
        QCOMPARE(int(r.charts.front().series.size()), 2);
        QCOMPARE(r.charts.front().series[0].y, std::vector<double>({0.1, 0.2, 0.3}));
        QVERIFY(std::find(r.facts.begin(), r.facts.end(), std::pair<QString, QString>("Status", "interrupted")) != r.facts.end());
    }

    // A recording's trace breaks where its samples stop (a tare in the middle of it): every row
    // is in the trace, and the run after the hole starts at its first row.
    void reportTracesBreakWhereTheSamplesStop()
    {
        QTemporaryDir dir;
        const QString rec = dir.filePath("20260301-120000");
        QDir().mkpath(rec);
        writeFile(rec + "/samples.csv", samples(3.0, 1.5));
        SessionInfo info;
        QString error;
        QVERIFY2(readSessionInfo(rec, &info, &error), qPrintable(error));
        SessionReport r;
        QVERIFY2(buildSessionReport(info, &r, &error), qPrintable(error));
        const ChartSeries& forward = r.charts.front().series.front();
        QCOMPARE(forward.x.size(), std::size_t(301));
        QCOMPARE(forward.run_starts, std::vector<std::size_t>{151});
        QCOMPARE(forward.x[150], 1.5);
        QCOMPARE(forward.x[151], 3.51);
    }
};

QTEST_MAIN(TestSessionInfo)
#include "tst_session_info.moc"
