// The CSV writer and reader: metadata, units in the header, empty cells, refusals with a line.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/sample_csv.h"

using namespace finlab;

class TestCsv : public QObject {
    Q_OBJECT
private slots:
    void roundTripKeepsEveryDigitAndEmptyCells()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("x.csv");
        CsvWriter w;
        QString e;
        QVERIFY(w.open(path, &e));
        w.writeMeta("rig", "sim");
        w.writeHeader({"t_s", "fx_N"});
        w.writeRow({0.1, 1.0 / 3.0});
        w.writeRow({0.2, NAN});
        QVERIFY(w.close(&e));

        CsvTable t;
        QVERIFY2(CsvTable::read(path, &t, &e), qPrintable(e));
        QCOMPARE(t.meta.value("rig"), QString("sim"));
        QCOMPARE(t.columns, QStringList({"t_s", "fx_N"}));
        QCOMPARE(t.rows(), std::size_t(2));
        QCOMPARE(t.values("fx_N")[0], 1.0 / 3.0);  // shortest round-trip text, exact
        QVERIFY(std::isnan(t.values("fx_N")[1]));
    }

    void refusesTextWhereANumberBelongsNamingTheLine()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# units: SI\nt_s,fx_N\n0,1\n0.01,abc\n");
        f.close();
        CsvTable t;
        QString e;
        QVERIFY(!CsvTable::read(path, &t, &e));
        QVERIFY2(e.contains("bad.csv:4") && e.contains("fx_N") && e.contains("abc"), qPrintable(e));

        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("t_s,fx_N\n0,1,2\n");
        f.close();
        QVERIFY(!CsvTable::read(path, &t, &e));
        QVERIFY2(e.contains(":2"), qPrintable(e));
        QVERIFY(!CsvTable::read(dir.filePath("missing.csv"), &t, &e));
        QVERIFY(e.contains("missing.csv"));
    }

    void aTornLastLineOfAFinLabFileIsLeftOutAndNoOther()
    {
        const QByteArray head = "# software: FinLab 0.1.0\nt_s,fx_N,fy_N\n0,1.5,2\n0.01,1.25,-3\n";
        CsvTable t;
        QString e;
        // Cut anywhere in the third row: the first two read, the torn one is left out and said so.
        const QByteArray row = "0.02,1.125,-4.0625";
        for (int cut = 1; cut <= row.size(); ++cut) {
            QVERIFY2(CsvTable::parse(head + row.left(cut), "x.csv", &t, &e), qPrintable(e));
            QCOMPARE(t.rows(), std::size_t(2));
            QVERIFY(t.torn_last_line);
            QCOMPARE(t.values("fy_N").back(), -3.0);
        }
        // A whole last line is read, and nothing is torn.
        QVERIFY(CsvTable::parse(head + row + "\n", "x.csv", &t, &e));
        QCOMPARE(t.rows(), std::size_t(3));
        QVERIFY(!t.torn_last_line);
        QCOMPARE(t.values("fy_N").back(), -4.0625);
        // Only the last line may be torn: a short line before it is still an error with its line.
        QVERIFY(!CsvTable::parse(head + "0.02,1\n0.03,1,2", "x.csv", &t, &e));
        QVERIFY2(e.contains("x.csv:5"), qPrintable(e));
        // A file not written by FinLab keeps a last row without a line end (editors leave it out)...
        QVERIFY(CsvTable::parse("t_s,fx_N\n0,1\n0.01,2", "y.csv", &t, &e));
        QCOMPARE(t.rows(), std::size_t(2));
        QVERIFY(!t.torn_last_line);
        // ... and refuses one that is incomplete.
        QVERIFY(!CsvTable::parse("t_s,fx_N\n0,1\n0.01", "y.csv", &t, &e));
        QVERIFY2(e.contains("y.csv:3"), qPrintable(e));
    }

    void sampleCsvHasThePaperColumnsAndMetadata()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("s.csv");
        SampleCsvHeader h;
        h.rig = {{"rig", "sim"}, {"fin", "polyester-1.016-large"}, {"seed", "3"}, {"bar_length_m", 0.15}};
        h.tare.valid = true;
        h.tare.offset = {1, 2, 3, 0.1, 0.2, 0.3};
        h.parameters = {{"a_deg", 60}};
        SampleCsvWriter w;
        QString e;
        QVERIFY(w.open(path, h, &e));
        ProcessedSample s;
        s.raw.t_s = 0.01;
        s.raw.wrench = {1.5, 0, 0, 0, -0.075, 0};
        s.raw.waveform = {60, 0, 1.4};
        s.forward_N = 0.5;
        w.write(s);
        QVERIFY(w.close(&e));
        CsvTable t;
        QVERIFY(CsvTable::read(path, &t, &e));
        QCOMPARE(t.columns, sampleCsvColumns());
        QCOMPARE(t.columns.mid(0, 7), QStringList({"t_s", "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"}));
        QCOMPARE(t.meta.value("fin"), QString("polyester-1.016-large"));
        QCOMPARE(t.meta.value("seed"), QString("3"));
        QVERIFY(t.meta.value("tare_offsets").startsWith("1 2 3 0.1 0.2 0.3"));
        QVERIFY(t.meta.value("software").startsWith("FinLab "));
        QCOMPARE(t.values("my_Nm")[0], -0.075);
        QCOMPARE(t.values("f_Hz")[0], 1.4);
        QVERIFY(std::isnan(t.values("forward_cycle_N")[0]));
    }
};

QTEST_APPLESS_MAIN(TestCsv)
#include "tst_csv.moc"
