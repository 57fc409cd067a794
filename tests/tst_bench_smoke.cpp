// finlab-bench runs one short iteration and writes the figures in the agreed JSON shape.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class TestBenchSmoke : public QObject {
    Q_OBJECT
private slots:
    void quickRunWritesEveryMetric()
    {
        QTemporaryDir dir;
        const QString json = dir.filePath("bench.json");
        QProcess p;
        p.start(FINLAB_BENCH_BIN, {"--quick", "--json", json});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject metrics = QJsonDocument::fromJson(f.readAll()).object().value("metrics").toObject();
        for (const char* name : {"pipeline_realtime_factor", "pipeline_vs_naive_window", "sim_realtime_factor",
                                 "plot_decimated_vs_all", "plot_1h_vs_10s", "memory_per_sample_ratio",
                                 "adaptive_test_share", "tracking_rmse_ratio", "latency_p99_share"}) {
            QVERIFY2(metrics.contains(name), name);
            const QJsonObject m = metrics.value(name).toObject();
            for (const char* key : {"value", "baseline", "ratio", "target"})
                QVERIFY2(m.value(key).isDouble(), key);
            QVERIFY(m.value("value").toDouble() > 0);
            QVERIFY(m.value("ratio").toDouble() > 0);
        }
        QVERIFY(QString::fromUtf8(p.readAllStandardOutput()).contains("sim_realtime_factor"));

        p.start(FINLAB_BENCH_BIN, {"--bogus"});
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), 2);
    }

    void aGroupRunsOnlyItsFigures()
    {
        QTemporaryDir dir;
        const QString json = dir.filePath("bench.json");
        QProcess p;
        p.start(FINLAB_BENCH_BIN, {"--quick", "--group", "pipeline", "--json", json});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject metrics = QJsonDocument::fromJson(f.readAll()).object().value("metrics").toObject();
        QCOMPARE(metrics.keys(), QStringList{"pipeline_vs_naive_window"});

        p.start(FINLAB_BENCH_BIN, {"--group", "plots"});
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("no group 'plots'"));
    }
};

QTEST_GUILESS_MAIN(TestBenchSmoke)
#include "tst_bench_smoke.moc"
