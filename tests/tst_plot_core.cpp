// The data logic behind the plots (core/plot) and the session recorder (core/session): what the
// GUI and `finlab plot` draw and write, without widgets.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "io/csv_table.h"
#include "io/sample_csv.h"
#include "plot/decimation.h"
#include "plot/plot_history.h"
#include "plot/window_stats.h"
#include "session/session_folder.h"
#include "session/session_recorder.h"

using namespace finlab;

class TestPlotCore : public QObject {
    Q_OBJECT
private slots:
    void decimationEndsWhenRoundingPutsARowOnItsColumnsEdge()
    {
        // (x - x0) / width floors to column 14, whose right edge computes to x itself: this input
        // used to loop for ever (a recording of that length, drawn or reported whole, hung).
        const double x1 = 9.24017964258589;
        std::vector<double> x, y;
        for (int i = 0; i <= 4000; ++i) {
            x.push_back(x1 * i / 4000.0);
            y.push_back(std::sin(i * 0.1));
        }
        x[75] = 0.17325336829848542;
        x.push_back(NAN);  // a missing time is skipped
        y.push_back(1.0);
        const QList<QPointF> pts = decimatePerColumn(x, y, 0, x.size(), 0.0, x1, 800);
        QVERIFY(!pts.isEmpty());
        QVERIFY(pts.size() <= 4 * 801);
        QCOMPARE(pts.last().x(), x1);
    }

    void decimationKeepsEveryColumnsExtremesAndEnds()
    {
        // An hour at 100 Hz of a noisy sine with a few spikes.
        const std::size_t n = 360000;
        std::vector<double> x(n), y(n);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = i * 0.01;
            y[i] = std::sin(2 * M_PI * 1.4 * x[i]) + 0.1 * std::sin(i * 7.7);
        }
        y[123456] = 9.0;
        y[234567] = -7.0;
        const int columns = 800;
        const QList<QPointF> pts = decimatePerColumn(x, y, 0, n, x.front(), x.back(), columns);
        QVERIFY(pts.size() <= 4 * columns + 4);
        QVERIFY(pts.size() > 2 * columns);
        QCOMPARE(pts.front(), QPointF(x.front(), y.front()));
        QCOMPARE(pts.back(), QPointF(x.back(), y.back()));
        double lo = 1e9, hi = -1e9;
        for (const QPointF& p : pts) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
        QCOMPARE(hi, 9.0);
        QCOMPARE(lo, -7.0);
        // Points stay in time order, so the line is drawn left to right.
        for (int i = 1; i < pts.size(); ++i)
            QVERIFY(pts[i].x() >= pts[i - 1].x());
        // Per column: the decimated min and max equal the data's.
        const double width = (x.back() - x.front()) / columns;
        for (int c : {0, 17, 400, 799}) {
            double dlo = 1e9, dhi = -1e9, plo = 1e9, phi = -1e9;
            for (std::size_t i = 0; i < n; ++i)
                if (std::floor(x[i] / width) == c) {
                    dlo = std::min(dlo, y[i]);
                    dhi = std::max(dhi, y[i]);
                }
            for (const QPointF& p : pts)
                if (std::floor(p.x() / width) == c) {
                    plo = std::min(plo, p.y());
                    phi = std::max(phi, p.y());
                }
            QCOMPARE(plo, dlo);
            QCOMPARE(phi, dhi);
        }
    }

    void shortSeriesPassThroughAndNanIsLeftOut()
    {
        std::vector<double> x{0, 1, 2, 3, 4}, y{1, NAN, 3, 4, NAN};
        const QList<QPointF> pts = decimatePerColumn(x, y, 0, x.size(), 0, 4, 100);
        QCOMPARE(pts, (QList<QPointF>{{0, 1}, {2, 3}, {3, 4}}));
        QVERIFY(decimatePerColumn(x, y, 3, 3, 0, 4, 100).isEmpty());
    }

    // Where the samples stop (a tare, an outage) the line must break: the same points, in runs
    // split exactly at the hole, whether the rows are drawn as they are or decimated, with the
    // pyramid or by the scan; a hole narrower than the gap, or no gap asked for, joins them.
    void gapsSplitTheLineIntoRunsOfTheSamePoints()
    {
        PlotHistory h({"t", "v"});
        for (int i = 0; i < 360000; ++i) {
            double t = i * 0.01;
            if (t >= 1800.0)
                t += 2.0;  // the sensor away for 2 s
            double v = std::sin(i * 0.05);
            if (i >= 90000 && i < 90010)
                v = NAN;  // 0.1 s without a value: not a gap at 0.25 s
            if (i >= 120000 && i < 120050)
                v = NAN;  // 0.5 s without a value (a cycle mean restarting): a gap
            h.append({t, v});
        }
        const auto& x = h.values(0);
        const auto& y = h.values(1);
        auto concatenated = [](const QList<QList<QPointF>>& runs) {
            QList<QPointF> all;
            for (const QList<QPointF>& run : runs)
                all += run;
            return all;
        };
        struct View {
            double x0, x1;
            int columns;
            int runs;
        };
        // Rows drawn as they are (20 s at 800 columns), decimated around the hole (0.1 s per
        // column), the whole hour (4.5 s per column: a column edge, at 1801.0 s, falls in the 2 s
        // hole, which breaks the line; the 0.5 s one lies inside a column and cannot show), and
        // windows round the NaN runs (0.2 s per column: the 0.5 s run breaks the line, the
        // 0.1 s one does not).
        for (const View& v : {View{1790, 1810, 800, 2}, View{1790, 1810, 200, 2}, View{0, x.back(), 800, 2},
                              View{1195, 1205, 50, 2}, View{895, 905, 50, 1}}) {
            const auto [first, last] = h.range(0, v.x0, v.x1);
            const QList<QPointF> points = decimatePerColumn(x, y, first, last, v.x0, v.x1, v.columns);
            const QList<QList<QPointF>> runs = decimateInRuns(x, y, first, last, v.x0, v.x1, v.columns, 0.25);
            QCOMPARE(runs.size(), v.runs);
            QCOMPARE(concatenated(runs), points);
            QCOMPARE(decimateInRuns(x, y, first, last, v.x0, v.x1, v.columns, 0.25, &h.extremes(1)), runs);
            for (int k = 1; k < runs.size(); ++k)
                QVERIFY2(runs[k].front().x() - runs[k - 1].back().x() > 0.25,
                         qPrintable(QString("%1 .. %2").arg(runs[k - 1].back().x()).arg(runs[k].front().x())));
            const QList<QList<QPointF>> joined = decimateInRuns(x, y, first, last, v.x0, v.x1, v.columns,
                                                                std::numeric_limits<double>::infinity());
            QCOMPARE(joined.size(), 1);
            QCOMPARE(joined.front(), points);
        }
        // Split where the sensor was away: the last point before it and the first after.
        const auto [first, last] = h.range(0, 1790, 1810);
        const QList<QList<QPointF>> runs = decimateInRuns(x, y, first, last, 1790, 1810, 200, 0.25);
        QCOMPARE(runs[0].back().x(), x[179999]);
        QCOMPARE(runs[1].front().x(), x[180000]);
        QVERIFY(decimateInRuns(x, y, 5, 5, 0, 1, 100, 0.25).isEmpty());
    }

    void pyramidDecimationEqualsTheScan()
    {
        // Jittered times, plateaus (ties), NaN runs and a NaN prefix as cycle means have: the
        // pyramid must pick exactly the rows the scan picks, for every range and width.
        PlotHistory h({"t", "v", "mean"});
        std::uint32_t seed = 12345;
        const auto rnd = [&] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0; };
        double t = 0;
        for (int i = 0; i < 50003; ++i) {
            t += 0.005 + 0.01 * rnd();
            double v = std::round(rnd() * 20.0) / 4.0;  // few distinct values: many ties
            if (i % 997 < 40) v = NAN;
            if (i == 31337) v = 99.0;
            h.append({t, v, i < 700 ? NAN : std::sin(i * 0.01)});
        }
        const auto& x = h.values(0);
        QCOMPARE(h.extremes(1).indexedRows(), std::size_t(50000));  // whole blocks only
        CsvTable table;
        table.columns = h.columns();
        table.data = {x, h.values(1), h.values(2)};
        const PlotHistory copy = PlotHistory::fromTable(table);
        int compared = 0;
        for (int c : {1, 2})
            for (const auto& [a, b] : {std::pair{0.0, x.back()}, {3.3, 77.7}, {0.0, 5.0}, {12.0, 250.1}, {x[49990], x.back()}})
                for (int columns : {7, 100, 1193}) {
                    const auto [first, last] = h.range(0, a, b);
                    const QList<QPointF> scan = decimatePerColumn(x, h.values(c), first, last, a, b, columns);
                    QCOMPARE(decimatePerColumn(x, h.values(c), first, last, a, b, columns, &h.extremes(c)), scan);
                    QCOMPARE(decimatePerColumn(x, copy.values(c), first, last, a, b, columns, &copy.extremes(c)), scan);
                    ++compared;
                }
        QCOMPARE(compared, 30);
        // The spike survives a whole-history view through the pyramid.
        const QList<QPointF> all = decimatePerColumn(x, h.values(1), 0, h.rows(), 0, x.back(), 50, &h.extremes(1));
        QVERIFY(std::any_of(all.begin(), all.end(), [](const QPointF& p) { return p.y() == 99.0; }));
        // Extremes of a range: the first row of the minimum and of the maximum, NaN left out.
        const MinMaxPyramid::Extremes e = h.extremes(1).extremes(h.values(1), 100, 40000);
        std::size_t i_min = 100, i_max = 100;
        for (std::size_t i = 100; i < 40000; ++i) {
            const double v = h.values(1)[i];
            if (std::isnan(v)) continue;
            if (std::isnan(h.values(1)[i_min]) || v < h.values(1)[i_min]) i_min = i;
            if (std::isnan(h.values(1)[i_max]) || v > h.values(1)[i_max]) i_max = i;
        }
        QCOMPARE(e.i_min, i_min);
        QCOMPARE(e.i_max, i_max);
        QCOMPARE(h.extremes(2).extremes(h.values(2), 0, 600).i_min, MinMaxPyramid::npos);
        h.clear();
        QCOMPARE(h.extremes(1).indexedRows(), std::size_t(0));
    }

    void historyFindsTheVisibleRowsAndReadsTables()
    {
        PlotHistory h = PlotHistory::forSamples();
        QCOMPARE(h.columns(), sampleCsvColumns());
        for (int i = 0; i < 1000; ++i) {
            ProcessedSample s;
            s.raw.t_s = i * 0.01;
            s.forward_N = i;
            h.appendSample(s);
        }
        QCOMPARE(h.rows(), std::size_t(1000));
        const auto [first, last] = h.range(h.column("t_s"), 2.0, 3.0);
        QCOMPARE(first, std::size_t(200));
        QCOMPARE(last, std::size_t(301));
        QCOMPARE(h.values(h.column("forward_N"))[250], 250.0);
        CsvTable t;
        t.columns = {"t", "v"};
        t.data = {{0, 1, 2}, {5, 6, 7}};
        const PlotHistory from = PlotHistory::fromTable(t);
        QCOMPARE(from.rows(), std::size_t(3));
        QCOMPARE(from.values(from.column("v"))[2], 7.0);
    }

    void windowStatisticsCursorValuesAndForceVector()
    {
        std::vector<double> y{1, 2, NAN, 3, 4, 100};
        const RunningStats s = windowStats(y, 0, 5);
        QCOMPARE(s.count(), std::size_t(4));
        QCOMPARE(s.mean(), 2.5);
        QVERIFY(std::abs(s.sd() - std::sqrt(5.0 / 3.0)) < 1e-12);
        QCOMPARE(s.min(), 1.0);
        QCOMPARE(s.max(), 4.0);
        std::vector<double> x{0, 1, 2}, v{0, 10, 30};
        QCOMPARE(valueAt(x, v, 0.25), 2.5);
        QCOMPARE(valueAt(x, v, 1.5), 20.0);
        QCOMPARE(valueAt(x, v, 2.0), 30.0);
        QVERIFY(std::isnan(valueAt(x, v, 2.5)));
        const ForceVector ahead = forceVector(0.5, 0.0);
        QCOMPARE(ahead.magnitude_N, 0.5);
        QCOMPARE(ahead.angle_deg, 0.0);
        const ForceVector side = forceVector(0.3, 0.4);
        QVERIFY(std::abs(side.magnitude_N - 0.5) < 1e-12);
        QVERIFY(std::abs(side.angle_deg - 53.130102354) < 1e-6);
        QVERIFY(std::abs(forceVector(-1, 0).angle_deg - 180.0) < 1e-12);
    }

    void recorderWritesTheSessionFolder()
    {
        QTemporaryDir dir;
        SessionRecorder rec;
        SampleCsvHeader header;
        header.rig = {{"rig", "sim"}, {"sample_rate_Hz", 100.0}};
        QString error;
        QVERIFY2(rec.start(dir.path(), header, "first notes", &error), qPrintable(error));
        QVERIFY(!rec.start(dir.path(), header, "again", &error));
        QVERIFY(error.contains("already"));
        for (int i = 0; i < 250; ++i) {
            ProcessedSample s;
            s.raw.t_s = 12.5 + i * 0.01;
            s.forward_N = 0.5;
            QVERIFY(rec.write(s, &error));
        }
        QVERIFY2(rec.stop("final notes", &error), qPrintable(error));
        QVERIFY(rec.folder().startsWith(dir.path()));
        CsvTable t;
        QVERIFY2(CsvTable::read(QDir(rec.folder()).filePath("samples.csv"), &t, &error), qPrintable(error));
        QCOMPARE(t.rows(), std::size_t(250));
        QCOMPARE(t.columns, sampleCsvColumns());
        QCOMPARE(t.values("t_s").front(), 0.0);  // starts at 0 like finlab record
        QCOMPARE(t.values("t_s")[100], 1.0);
        QFile notes(QDir(rec.folder()).filePath("notes.txt"));
        QVERIFY(notes.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(notes.readAll()), QString("final notes"));
        // A second session gets its own folder, even within the same second.
        QVERIFY(rec.start(dir.path(), header, "", &error));
        QVERIFY(rec.stop("", &error));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size(), 2);
    }

    void newSessionFoldersAreNamedAfterKindAndTimeAndNeverReused()
    {
        QTemporaryDir dir;
        const QDateTime when(QDate(2026, 12, 14), QTime(10, 15, 0));
        QCOMPARE(newSessionFolder(dir.path(), "track", when), dir.filePath("track-20261214-101500"));
        QCOMPARE(newSessionFolder(dir.path(), QString(), when), dir.filePath("20261214-101500"));
        QVERIFY(QDir(dir.path()).mkdir("track-20261214-101500"));
        QCOMPARE(newSessionFolder(dir.path(), "track", when), dir.filePath("track-20261214-101500-2"));
        QVERIFY(QDir(dir.path()).mkdir("track-20261214-101500-2"));
        QCOMPARE(newSessionFolder(dir.path(), "track", when), dir.filePath("track-20261214-101500-3"));
        QCOMPARE(newSessionFolder(dir.path(), "sweep", when), dir.filePath("sweep-20261214-101500"));

        // Made by the call that names it: a folder another window or process made after the
        // name was chosen is not taken as this run's (newSessionFolder then mkpath would share it).
        QString error;
        const QString named = newSessionFolder(dir.path(), "sweep", when);
        QVERIFY(QDir(dir.path()).mkdir("sweep-20261214-101500"));  // the other run, in between
        QCOMPARE(makeSessionFolder(dir.path(), "sweep", &error, when), dir.filePath("sweep-20261214-101500-2"));
        QVERIFY(named != dir.filePath("sweep-20261214-101500-2"));
        QCOMPARE(makeSessionFolder(dir.path(), "sweep", &error, when), dir.filePath("sweep-20261214-101500-3"));
        QVERIFY(QFileInfo(dir.filePath("sweep-20261214-101500-3")).isDir());
        QCOMPARE(makeSessionFolder(dir.filePath("new/sessions"), QString(), &error, when),
                 dir.filePath("new/sessions/20261214-101500"));  // the sessions folder made too
        QFile blocker(dir.filePath("blocker"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        QVERIFY(makeSessionFolder(dir.filePath("blocker"), QString(), &error, when).isEmpty());
        QCOMPARE(error, dir.filePath("blocker") + ": cannot create the folder");
        QVERIFY(makeSessionFolder(dir.filePath("blocker/inner"), "track", &error, when).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestPlotCore)
#include "tst_plot_core.moc"
