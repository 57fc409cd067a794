// `finlab plot` as an operator runs it on a machine without a display: the real binary, the
// files it writes, its messages and exit codes.
#include <QImage>
#include <QProcess>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>

namespace {
struct Run {
    int code = -1;
    QString out, err;
};

Run runFinlab(const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");  // no display, and no platform chosen: the command picks offscreen
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    p.setProcessEnvironment(env);
    p.start(FINLAB_BIN, args);
    if (!p.waitForFinished(60000))
        qFatal("finlab %s did not finish", qPrintable(args.join(' ')));
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

int distinctColours(const QImage& image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    return colours.size();
}
}  // namespace

class TestPlotCli : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString csv_;

private slots:
    void initTestCase()
    {
        csv_ = dir_.filePath("run.csv");
        const Run r = runFinlab({"record", "--a", "60", "--f", "1.4", "--duration", "10", "--out", csv_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    void rendersPngSvgAndPdfWithoutDisplay()
    {
        const QString png = dir_.filePath("p.png"), svg = dir_.filePath("p.svg"), pdf = dir_.filePath("p.pdf");
        Run r = runFinlab({"plot", "--in", csv_, "--x", "t_s", "--y", "forward_N,forward_cycle_N", "--out", png,
                           "--width", "900", "--height", "500", "--title", "best regime"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("plotted 2 column(s), 1000 rows"), qPrintable(r.out));
        QImage image(png);
        QCOMPARE(image.size(), QSize(900, 500));
        QVERIFY2(distinctColours(image) > 20, "the PNG is nearly blank");

        r = runFinlab({"plot", "--in", csv_, "--y", "fx_N,fy_N,fz_N", "--out", svg, "--width", "640", "--height", "400"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QCOMPARE(renderer.viewBox(), QRect(0, 0, 640, 400));
        QFile svg_file(svg);
        QVERIFY(svg_file.open(QIODevice::ReadOnly));
        const QByteArray svg_text = svg_file.readAll();
        QVERIFY(svg_text.count("<polyline") + svg_text.count("<path") > 3);
        QVERIFY(svg_text.contains("fy_N"));  // the legend is text, not pixels

        r = runFinlab({"plot", "--in", csv_, "--y", "theta_deg", "--out", pdf});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QFile pdf_file(pdf);
        QVERIFY(pdf_file.open(QIODevice::ReadOnly));
        const QByteArray pdf_bytes = pdf_file.readAll();
        QVERIFY(pdf_bytes.startsWith("%PDF-"));
        QVERIFY(pdf_bytes.trimmed().endsWith("%%EOF"));
        QVERIFY(pdf_bytes.size() > 5000);
    }

    void badInputSaysWhatIsWrong()
    {
        Run r = runFinlab({"plot", "--in", csv_, "--y", "forward_N,nope", "--out", dir_.filePath("x.png")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--y") && r.err.contains("'nope'"), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        r = runFinlab({"plot", "--in", csv_, "--y", "forward_N", "--out", dir_.filePath("x.jpg")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--out"), qPrintable(r.err));
        r = runFinlab({"plot", "--in", dir_.filePath("missing.csv"), "--y", "a", "--out", dir_.filePath("x.png")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("missing.csv"), qPrintable(r.err));
        r = runFinlab({"plot", "--in", csv_, "--x", "theta_deg", "--y", "fx_N", "--out", dir_.filePath("x.png")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("decreases"), qPrintable(r.err));
        r = runFinlab({"plot", "--in", csv_, "--y", "fx_N", "--width", "5", "--out", dir_.filePath("x.png")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--width"), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir_.filePath("x.png")));
    }
};

QTEST_GUILESS_MAIN(TestPlotCli)
#include "tst_plot_cli.moc"
