// With an hour of 100 Hz history in the plots and the whole history shown, the event loop stays
// responsive while the ~30 Hz refresh runs: a measurement with a generous bound, not a speed
// target (those are in bench/).
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

#include "language.h"
#include "main_window.h"
#include "plots_panel.h"
#include "rig/acquisition.h"

using namespace finlab;
using namespace finlab::ui;

class TestGuiLatency : public QObject {
    Q_OBJECT
private slots:
    void staysResponsiveWithAnHourOfHistory()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("finlab.ini"), QSettings::IniFormat);
        settings.setValue("language", "en");
        Language language;
        MainWindow w([](const RigSpec&, const SimRigConfig& c, QString*) { return std::make_unique<SimRig>(c); },
                     &settings, &language);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));

        // An hour of the best regime from the simulator in virtual time, into the plot history.
        SimRig rig;
        QString error;
        QVERIFY(rig.open(&error));
        AcquisitionPipeline pipeline;
        AcquisitionLoop loop(rig, pipeline);
        QVERIFY(loop.tare(2.0, &error));
        QVERIFY(rig.setWaveform({60.0, 0.0, 1.4}, &error));
        PlotHistory& history = w.session()->history();
        const std::size_t hour = 360000;
        QVERIFY(loop.runUntil([&](const ProcessedSample& s) {
            history.appendSample(s);
            return history.rows() >= hour;
        }, &error));
        rig.close();
        QCOMPARE(history.rows(), hour);

        w.plotsPanel()->setWindowSeconds(0.0);  // the whole hour on screen
        QElapsedTimer refresh;
        refresh.start();
        w.refreshNow();
        const qint64 one_refresh_ms = refresh.elapsed();
        for (PlotView* p : w.plotsPanel()->plots()) {
            QCOMPARE(p->visibleRange().second - p->visibleRange().first, history.values(0).back() - history.values(0).front());
            // Decimated per pixel column: at most 4 points per column reach Qt Charts.
            for (qsizetype n : p->drawnPointCounts())
                QVERIFY2(n > 0 && n <= 4 * p->chart()->plotArea().width() + 8, qPrintable(p->title()));
        }

        // Samples keep arriving (100 Hz, as the acquisition thread would hand them over), so every
        // refresh of the window's timer redraws the whole hour. 60 zero-timeouts are posted
        // meanwhile (about 2 s).
        QTimer feed;
        ProcessedSample next = loop.last();
        connect(&feed, &QTimer::timeout, this, [&] {
            for (int k = 0; k < 2; ++k) {
                next.raw.t_s += 0.01;
                history.appendSample(next);
            }
        });
        feed.start(20);
        QList<qint64> latencies;
        QElapsedTimer clock;
        clock.start();
        for (int i = 0; i < 60; ++i) {
            bool fired = false;
            const qint64 posted = clock.elapsed();
            QTimer::singleShot(0, this, [&] {
                latencies.append(clock.elapsed() - posted);
                fired = true;
            });
            QTRY_VERIFY_WITH_TIMEOUT(fired, 5000);
            QTest::qWait(30);
        }
        feed.stop();
        std::sort(latencies.begin(), latencies.end());
        qInfo("one refresh of the whole hour: %lld ms; 0-ms timer latency: median %lld ms, max %lld ms",
              one_refresh_ms, latencies[latencies.size() / 2], latencies.back());
#if defined(__SANITIZE_ADDRESS__)
        // Under AddressSanitizer one refresh of the hour alone can take longer than the bound
        // (325 ms was seen on a loaded machine): the bound is checked in the normal build.
        qInfo("sanitized build: the 200 ms bound is checked in the normal build");
#else
        QVERIFY2(latencies.back() < 200, "the event loop stalled for 200 ms or more");
#endif
    }
};

QTEST_MAIN(TestGuiLatency)
#include "tst_gui_latency.moc"
