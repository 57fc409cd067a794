// The main window driven as an operator drives it, on the simulated rig at x20 and the
// offscreen platform: connect, flap, watch the series fill, pause, cursors, zoom, a refused
// command, exports, record and replay, language, tooltips, remembered settings, Esc.
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <QSlider>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QValueAxis>
#include <QGraphicsTextItem>
#include <QtTest>
#include <cmath>

#include "io/csv_table.h"
#include "io/sample_csv.h"
#include "language.h"
#include "main_window.h"
#include "plot/data_chart_view.h"
#include "plot/nice_axis.h"
#include "plot/plot_history.h"
#include "plot/plot_view.h"
#include "plot/polar_view.h"
#include "plot/scatter_view.h"
#include "plot/window_stats.h"
#include "plots_panel.h"
#include "recording_panel.h"
#include "rig_panel.h"
#include "session/system_info.h"
#include "session_status_bar.h"
#include "stats_panel.h"
#include "tail_panel.h"
#include "tow_controls.h"
#include "support/find_widget.h"

using namespace finlab;
using namespace finlab::testing;
using namespace finlab::ui;

namespace {
RigFactory simOnly()
{
    return [](const RigSpec& spec, const SimRigConfig& sim, QString* error) -> std::unique_ptr<Rig> {
        if (!spec.simulated) {
            *error = QStringLiteral("no hardware in the tests");
            return nullptr;
        }
        return std::make_unique<SimRig>(sim);
    };
}

double lastValue(const PlotHistory& h, const char* column) { return h.values(h.column(column)).back(); }

QPoint plotPoint(PlotView* plot, double fx)
{
    const QRectF a = plot->chart()->plotArea();
    return QPoint(static_cast<int>(std::lround(a.left() + fx * a.width())), static_cast<int>(a.center().y()));
}
}  // namespace

namespace {
// Every text a chart view draws (tick labels, titles, legend), as drawn.
QStringList drawnTexts(QGraphicsView& view)
{
    QStringList texts;
    for (QGraphicsItem* item : view.scene()->items())
        if (auto* text = dynamic_cast<QGraphicsTextItem*>(item); text && text->isVisible() && !text->toPlainText().isEmpty())
            texts << text->toPlainText();
    return texts;
}
}  // namespace

class TestGui : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::unique_ptr<QSettings> settings_;
    std::unique_ptr<Language> language_;
    std::unique_ptr<MainWindow> w_;
    QString recorded_csv_;

    RigSession* session() { return w_->session(); }
    PlotView* thrust() { return w_->plotsPanel()->thrustPlot(); }

private slots:
    void initTestCase()
    {
        settings_ = std::make_unique<QSettings>(dir_.filePath("finlab.ini"), QSettings::IniFormat);
        settings_->setValue("language", "en");
        language_ = std::make_unique<Language>();
        w_ = std::make_unique<MainWindow>(simOnly(), settings_.get(), language_.get());
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    }

    void saysWhenAHardwareRigCannotBeBuilt()
    {
        auto* kind = child<QComboBox>(w_.get(), "rigKind");
        kind->setCurrentIndex(1);
        QVERIFY(child<QWidget>(w_.get(), "ft300Port")->isVisibleTo(w_.get()));
        QVERIFY(!child<QWidget>(w_.get(), "simSeed")->isVisibleTo(w_.get()));
        child<QComboBox>(w_.get(), "ft300Port")->setCurrentText("/dev/ttyUSB9");
        QCOMPARE(w_->rigPanel()->spec().ft300_port, QString("/dev/ttyUSB9"));
        QVERIFY(!w_->rigPanel()->connectRig());
        QVERIFY(!session()->isConnected());
        QVERIFY2(w_->statusBar()->currentMessage().contains("no hardware in the tests"),
                 qPrintable(w_->statusBar()->currentMessage()));
        kind->setCurrentIndex(0);
    }

    void connectsTheSimulatedRigAndTares()
    {
        child<QComboBox>(w_.get(), "simSpeed")->setCurrentIndex(2);  // x20
        QCOMPARE(w_->rigPanel()->simSpeed(), 20.0);
        QTest::mouseClick(child<QPushButton>(w_.get(), "connectButton"), Qt::LeftButton);
        QVERIFY(session()->isConnected());
        QCOMPARE(child<QPushButton>(w_.get(), "connectButton")->text(), QString("Disconnect"));
        QCOMPARE(child<QLabel>(w_.get(), "identityLabel")->text(), QString("simulated tank, Polyester 1.016 mm, large, seed 1"));
        QVERIFY(child<QLabel>(w_.get(), "identityLabel")->toolTip().contains("\nrig: sim\n"));
        QTRY_VERIFY(!session()->isTaring());
        QVERIFY(session()->tareOffsets().valid);
        // The simulated robot hangs on the bar: the tare takes its weight off Fz.
        QVERIFY(std::abs(session()->tareOffsets().offset[Fz]) > 0.5);
    }

    void startsFlappingAndTheSeriesFill()
    {
        w_->tailPanel()->setWaveform({60.0, 0.0, 1.4});
        QTest::mouseClick(child<QPushButton>(w_.get(), "startFlappingButton"), Qt::LeftButton);
        QVERIFY(session()->isFlapping());
        const std::size_t rows0 = session()->history().rows();
        // 12 s of rig time (0.6 s of wall time at x20): more than the 10 s window.
        QTRY_VERIFY(session()->history().rows() > rows0 + 1200);
        w_->refreshNow();
        for (PlotView* p : w_->plotsPanel()->plots())
            for (qsizetype n : p->drawnPointCounts().mid(0, 2))
                QVERIFY2(n > 100, qPrintable(p->title()));
        const auto range = thrust()->visibleRange();
        QCOMPARE(range.second - range.first, 10.0);  // the default 10 s window, following
        QCOMPARE(range.second, lastValue(session()->history(), "t_s"));
        // Paper's best regime: ~0.55 N forward, ~0 lateral, once whole cycles are in.
        QTRY_VERIFY(std::abs(lastValue(session()->history(), "forward_cycle_N") - 0.55) < 0.15);
        QVERIFY(std::abs(lastValue(session()->history(), "lateral_cycle_N")) < 0.15);
        QCOMPARE(lastValue(session()->history(), "a_deg"), 60.0);
        QVERIFY(w_->polarView()->magnitudeN() > 0.3);
        QVERIFY(std::abs(w_->polarView()->angleDeg()) < 20.0);  // mostly straight ahead
        w_->refreshNow();
        QTRY_VERIFY(w_->sessionStatusBar()->summary().contains("connected"));
        QVERIFY(w_->sessionStatusBar()->summary().contains("Simulated rig"));
    }

    void pauseHoldsTheViewWhileSamplesKeepComing()
    {
        w_->plotsPanel()->setActiveView(thrust());
        QTest::mouseClick(child<QPushButton>(w_.get(), "pauseButton"), Qt::LeftButton);
        QVERIFY(w_->plotsPanel()->isPaused());
        const auto range = thrust()->visibleRange();
        const std::size_t rows = session()->history().rows();
        QTRY_VERIFY(session()->history().rows() > rows + 300);
        w_->refreshNow();
        QCOMPARE(thrust()->visibleRange(), range);
    }

    void cursorsGiveDeltaTAndDeltaValue()
    {
        const auto [x0, x1] = thrust()->visibleRange();
        QTest::mouseClick(thrust()->viewport(), Qt::LeftButton, {}, plotPoint(thrust(), 0.25));
        QTest::mouseClick(thrust()->viewport(), Qt::LeftButton, Qt::ShiftModifier, plotPoint(thrust(), 0.75));
        QVERIFY(thrust()->cursor(0) && thrust()->cursor(1));
        const double pixel = (x1 - x0) / thrust()->chart()->plotArea().width();
        QVERIFY(std::abs(*thrust()->cursor(0) - (x0 + 0.25 * (x1 - x0))) < pixel);
        const double dt = *thrust()->cursor(1) - *thrust()->cursor(0);
        QVERIFY(std::abs(dt - 5.0) < 2 * pixel);
        w_->refreshNow();
        QVERIFY2(w_->statsPanel()->deltaText().contains(QString("Δt = %1 s").arg(dt, 0, 'f', 3)),
                 qPrintable(w_->statsPanel()->deltaText()));
        // Row "forward": value at cursor 1 and the difference, read off the history.
        const PlotHistory& h = session()->history();
        const auto& t = h.values(h.column("t_s"));
        const auto& f = h.values(h.column("forward_N"));
        const double v1 = valueAt(t, f, *thrust()->cursor(0)), v2 = valueAt(t, f, *thrust()->cursor(1));
        QTableWidget* table = w_->statsPanel()->table();
        QCOMPARE(table->item(0, 0)->text(), QString("forward"));
        QCOMPARE(table->item(0, 5)->text(), QString::number(v1, 'f', 4));
        QCOMPARE(table->item(0, 6)->text(), QString::number(v2, 'f', 4));
        QCOMPARE(table->item(0, 7)->text(), QString::number(v2 - v1, 'f', 4));
        QCOMPARE(table->horizontalHeaderItem(6)->text(), QString("Cursor 2"));
        // Figures right-aligned, so their digits line up; the series' names left.
        QCOMPARE(table->item(0, 5)->textAlignment(), int(Qt::AlignRight | Qt::AlignVCenter));
        QVERIFY(!(table->item(0, 0)->textAlignment() & Qt::AlignRight));
        // Statistics of the visible window, as RunningStats computes them.
        const auto [first, last] = h.range(h.column("t_s"), x0, x1);
        const RunningStats s = windowStats(f, first, last);
        QVERIFY(s.count() >= 999);
        QCOMPARE(table->item(0, 1)->text(), QString::number(s.mean(), 'f', 4));
        QCOMPARE(table->item(0, 2)->text(), QString::number(s.sd(), 'f', 4));
        QCOMPARE(table->item(0, 4)->text(), QString::number(s.max(), 'f', 4));
    }

    void wheelZoomsAndFollowReturns()
    {
        const auto [x0, x1] = thrust()->visibleRange();
        const QPoint at = plotPoint(thrust(), 0.5);
        QWheelEvent wheel(at, thrust()->viewport()->mapToGlobal(at), {}, QPoint(0, 240), Qt::NoButton, {},
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(thrust()->viewport(), &wheel);
        const auto zoomed = thrust()->visibleRange();
        QVERIFY(std::abs((zoomed.second - zoomed.first) - 0.64 * (x1 - x0)) < 1e-6);  // 0.8^2
        QTest::keyClick(thrust(), Qt::Key_Right);
        QVERIFY(thrust()->visibleRange().first > zoomed.first);
        QTest::mouseClick(child<QPushButton>(w_.get(), "resetViewButton"), Qt::LeftButton);
        QVERIFY(!w_->plotsPanel()->isPaused());
        QVERIFY(thrust()->isFollowing());
        w_->refreshNow();
        QCOMPARE(thrust()->visibleRange().second - thrust()->visibleRange().first, 10.0);
    }

    void refusesACommandOutsideTheLimitsWithTheReason()
    {
        w_->tailPanel()->setWaveform({60.0, 10.0, 1.4});  // a + |b| = 70 > 60
        const QString why = RigLimits{}.check({60.0, 10.0, 1.4});
        QVERIFY(!why.isEmpty());
        QCOMPARE(child<QLabel>(w_.get(), "refusalLabel")->text(), why);
        QVERIFY(child<QLabel>(w_.get(), "limitLabel")->text().contains("50.0°"));  // largest a at b = 10
        QTest::mouseClick(child<QPushButton>(w_.get(), "startFlappingButton"), Qt::LeftButton);
        QCOMPARE(session()->waveform().b_deg, 0.0);  // still the old command, not a clamped one
        QTRY_COMPARE(lastValue(session()->history(), "b_deg"), 0.0);
        QCOMPARE(w_->tailPanel()->waveform().a_deg, 60.0);  // the operator's value is left alone
        w_->tailPanel()->setWaveform({60.0, 0.0, 1.4});
        QVERIFY(child<QLabel>(w_.get(), "refusalLabel")->text().isEmpty());
    }

    void exportsImagesOfTheActivePlot()
    {
        QString error;
        const QString png = dir_.filePath("thrust.png"), svg = dir_.filePath("thrust.svg"), pdf = dir_.filePath("thrust.pdf");
        QVERIFY2(w_->exportActiveImage(png, QSize(800, 500), &error), qPrintable(error));
        QImage image(png);
        QCOMPARE(image.size(), QSize(800, 500));
        QSet<QRgb> colours;
        for (int y = 0; y < 500; y += 4)
            for (int x = 0; x < 800; x += 4)
                colours.insert(image.pixel(x, y));
        QVERIFY(colours.size() > 20);
        // A folder that does not exist yet (a fresh account's Pictures) is made.
        const QString nested = dir_.filePath("Pictures/plots/thrust.png");
        QVERIFY2(w_->exportActiveImage(nested, QSize(400, 300), &error), qPrintable(error));
        QCOMPARE(QImage(nested).size(), QSize(400, 300));
        QVERIFY(!w_->exportActiveImage("/proc/finlab/thrust.png", QSize(400, 300), &error));
        QVERIFY2(error == "/proc/finlab: cannot create the folder", qPrintable(error));
        QVERIFY2(w_->exportActiveImage(svg, QSize(1000, 600), &error), qPrintable(error));
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QCOMPARE(renderer.viewBox(), QRect(0, 0, 1000, 600));
        QFile s(svg);
        QVERIFY(s.open(QIODevice::ReadOnly));
        const QByteArray text = s.readAll();
        QVERIFY(text.contains("Forward and lateral force"));
        QVERIFY(text.count("<polyline") + text.count("<path") > 4);
        QVERIFY2(w_->exportActiveImage(pdf, QSize(842, 595), &error), qPrintable(error));
        QFile p(pdf);
        QVERIFY(p.open(QIODevice::ReadOnly));
        const QByteArray bytes = p.readAll();
        QVERIFY(bytes.startsWith("%PDF-") && bytes.trimmed().endsWith("%%EOF") && bytes.size() > 5000);
        // The polar view exports too; a bad suffix is refused with the file named.
        w_->plotsPanel()->setActiveView(w_->polarView());
        QVERIFY2(w_->exportActiveImage(dir_.filePath("polar.png"), QSize(500, 500), &error), qPrintable(error));
        QCOMPARE(QImage(dir_.filePath("polar.png")).size(), QSize(500, 500));
        QVERIFY(!w_->exportActiveImage(dir_.filePath("polar.jpg"), QSize(500, 500), &error));
        QVERIFY(error.contains("polar.jpg"));
        w_->plotsPanel()->setActiveView(thrust());
    }

    void exportsTheDataBehindAPlot()
    {
        QTest::mouseClick(child<QPushButton>(w_.get(), "pauseButton"), Qt::LeftButton);  // hold the range still
        QString error;
        const QString visible = dir_.filePath("visible.csv"), all = dir_.filePath("all.csv");
        QVERIFY2(w_->exportActiveData(visible, true, &error), qPrintable(error));
        QVERIFY2(w_->exportActiveData(all, false, &error), qPrintable(error));
        const std::size_t rows_all = session()->history().rows();
        const auto [x0, x1] = thrust()->visibleRange();
        QTest::mouseClick(child<QPushButton>(w_.get(), "pauseButton"), Qt::LeftButton);
        CsvTable v, a;
        QVERIFY2(CsvTable::read(visible, &v, &error), qPrintable(error));
        QVERIFY2(CsvTable::read(all, &a, &error), qPrintable(error));
        QCOMPARE(v.columns, (QStringList{"t_s", "forward_N", "lateral_N", "forward_cycle_N", "lateral_cycle_N"}));
        QVERIFY(v.rows() >= 1000 && v.rows() <= 1001);  // 10 s at 100 Hz
        QVERIFY(a.rows() <= rows_all && a.rows() > v.rows());
        QVERIFY(v.values("t_s").front() >= x0 && v.values("t_s").back() <= x1);
    }

    void recordsASessionAndReplaysIt()
    {
        w_->recordingPanel()->setBaseFolder(dir_.filePath("sessions"));
        QDir().mkpath(dir_.filePath("sessions"));
        child<QPlainTextEdit>(w_.get(), "recordNotes")->setPlainText("fin A, tank 3");
        QTest::mouseClick(child<QPushButton>(w_.get(), "recordButton"), Qt::LeftButton);
        QVERIFY(session()->isRecording());
        QCOMPARE(child<QPushButton>(w_.get(), "recordButton")->text(), QString("Stop recording"));
        QTRY_VERIFY(session()->recordedRows() >= 400);
        child<QPlainTextEdit>(w_.get(), "recordNotes")->appendPlainText("good run");
        const QString folder = session()->recordingFolder();
        recorded_csv_ = session()->recordingCsv();
        QTest::mouseClick(child<QPushButton>(w_.get(), "recordButton"), Qt::LeftButton);
        QVERIFY(!session()->isRecording());
        const quint64 rows = session()->recordedRows();

        CsvTable t;
        QString error;
        QVERIFY2(CsvTable::read(recorded_csv_, &t, &error), qPrintable(error));
        QCOMPARE(t.rows(), std::size_t(rows));
        // The count the window reports is the file's, the samples queued at the stop included.
        QVERIFY2(w_->statusBar()->currentMessage().startsWith(QString("Recorded %1 samples to ").arg(t.rows())),
                 qPrintable(w_->statusBar()->currentMessage()));
        QCOMPARE(t.columns, sampleCsvColumns());
        QCOMPARE(t.values("t_s").front(), 0.0);
        QVERIFY(std::abs(t.values("t_s")[100] - 1.0) < 1e-9);  // no sample lost: 100 Hz throughout
        QVERIFY(std::abs(t.values("t_s").back() - (rows - 1) * 0.01) < 1e-6);
        QVERIFY(t.meta.value("tare_offsets") != "none");
        QVERIFY(t.meta.value("parameters").contains("\"a_deg\":60"));
        QFile notes(QDir(folder).filePath("notes.txt"));
        QVERIFY(notes.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(notes.readAll()), QString("fin A, tank 3\ngood run"));

        QTest::mouseClick(child<QPushButton>(w_.get(), "connectButton"), Qt::LeftButton);  // disconnect
        QVERIFY(!session()->isConnected());
        QVERIFY(w_->recordingPanel()->openReplay(recorded_csv_));
        QCOMPARE(session()->history().rows(), t.rows());
        w_->plotsPanel()->setWindowSeconds(0.0);  // whole history
        QCOMPARE(child<QComboBox>(w_.get(), "windowBox")->currentIndex(), 6);
        w_->refreshNow();
        QCOMPARE(thrust()->visibleRange().first, 0.0);
        QCOMPARE(thrust()->visibleRange().second, t.values("t_s").back());
        QVERIFY(thrust()->drawnPointCounts()[0] > 100);
        QVERIFY(child<QLabel>(w_.get(), "recordState")->text().contains("samples.csv"));
        w_->refreshNow();
        QVERIFY(w_->sessionStatusBar()->summary().contains("Replay"));
        w_->plotsPanel()->setWindowSeconds(10.0);
    }

    void switchesLanguage()
    {
        w_->setLanguage("es");
        QCOMPARE(child<QPushButton>(w_.get(), "connectButton")->text(), QString("Conectar"));
        QCOMPARE(child<QPushButton>(w_.get(), "pauseButton")->text(), QString("Pausa"));
        QCOMPARE(child<QDockWidget>(w_.get(), "rigDock")->windowTitle(), QString("Banco"));
        QCOMPARE(w_->statsPanel()->table()->horizontalHeaderItem(1)->text(), QString("Media"));
        QCOMPARE(thrust()->title(), QString("Fuerza de avance y lateral"));
        QCOMPARE(w_->stopButton()->text(), QString("PARAR"));
        // Qt's own buttons (wizards, dialogs) speak it too.
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QString("Cancelar"));
        QCOMPARE(QCoreApplication::translate("QWizard", "&Next"), QString("Siguie&nte"));
        QCOMPARE(settings_->value("language").toString(), QString("es"));
        w_->setLanguage("en");
        QCOMPARE(child<QPushButton>(w_.get(), "connectButton")->text(), QString("Connect"));
        QCOMPARE(thrust()->title(), QString("Forward and lateral force"));
        QCOMPARE(w_->stopButton()->text(), QString("STOP"));
        QCOMPARE(QCoreApplication::translate("QWizard", "&Next"), QString("&Next"));
    }

    // A lab laptop's 1280 x 800 screen holds the whole window, in either language, connected
    // or not, and switching language back and forth does not widen it.
    void theWindowFitsALaptopScreen()
    {
        auto report = [&] {
            QString parts;
            for (QWidget* child : w_->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
                parts += QString(" %1 %2x%3;").arg(child->objectName().isEmpty() ? child->metaObject()->className() : child->objectName())
                             .arg(child->minimumSizeHint().width()).arg(child->minimumSizeHint().height());
            QString bar;
            for (QWidget* child : w_->findChild<QWidget*>("plotsPanel")->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
                bar += QString(" %1 %2;").arg(child->objectName()).arg(child->minimumSizeHint().width());
            return QString("%4 window %1x%2:%3 |%5").arg(w_->minimumSizeHint().width()).arg(w_->minimumSizeHint().height()).arg(parts, settings_->value("language").toString(), bar);
        };
        if (!session()->isConnected())
            QTest::mouseClick(child<QPushButton>(w_.get(), "connectButton"), Qt::LeftButton);
        QVERIFY(session()->isConnected());
        for (const char* language : {"en", "es", "en", "es", "en"}) {
            w_->setLanguage(language);
            QApplication::processEvents();
            QVERIFY2(w_->minimumSizeHint().width() <= 1280 && w_->minimumSizeHint().height() <= 760, qPrintable(report()));
            w_->resize(1280, 760);
            QApplication::processEvents();
            QVERIFY2(w_->width() <= 1280 && w_->height() <= 760, qPrintable(QString("%1x%2 ").arg(w_->width()).arg(w_->height()) + report()));
            // Nothing in the docks is squeezed below its own size.
            for (const char* name : {"simSeed", "finPreset", "simSpeed", "connectButton"}) {
                auto* widget = child<QWidget>(w_.get(), name);
                QVERIFY2(widget->height() >= widget->minimumSizeHint().height(),
                         qPrintable(QString("%1: %2 px high, needs %3").arg(name).arg(widget->height()).arg(widget->minimumSizeHint().height())));
            }
        }
        qInfo("%s", qPrintable(report()));
    }

    void everyControlHasATooltip()
    {
        QStringList missing;
        const QList<QWidget*> widgets = w_->findChildren<QWidget*>();
        for (QWidget* c : widgets) {
            const bool control = qobject_cast<QAbstractButton*>(c) || qobject_cast<QAbstractSpinBox*>(c)
                                 || qobject_cast<QComboBox*>(c) || qobject_cast<QSlider*>(c) || qobject_cast<QLineEdit*>(c)
                                 || qobject_cast<QPlainTextEdit*>(c) || qobject_cast<ChartView*>(c);
            // Qt's own parts (dock title buttons, a spin box's line edit, a combo's inner edit) are not ours.
            if (!control || c->objectName().startsWith("qt_") || qobject_cast<QAbstractSpinBox*>(c->parentWidget())
                || qobject_cast<QComboBox*>(c->parentWidget()) || qobject_cast<QAbstractItemView*>(c->parentWidget()))
                continue;
            if (c->toolTip().isEmpty())
                missing << QStringLiteral("%1 (%2)").arg(c->objectName(), c->metaObject()->className());
        }
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join(", ")));
    }

    // The tow on the simulated rig: the travel shown against the tank, a tow beyond it refused
    // with the reason, a tow that ends by itself after its time (in sample time), one that Esc
    // stops, and a recording started while towing says so in its parameters.
    void towsTheRigAndStopsTheTow()
    {
        if (!session()->isConnected())
            QVERIFY(w_->rigPanel()->connectRig());
        QTRY_VERIFY(!session()->isTaring());
        auto* controls = w_->tailPanel()->towControls();
        QVERIFY(controls->isVisibleTo(w_.get()));
        auto* button = child<QPushButton>(w_.get(), "towButton");
        auto* travel = child<QLabel>(w_.get(), "towTravel");
        controls->setTow(0.2, 5.0);
        QCOMPARE(travel->text(), QString("a tow at 0.2 m/s for 5 s travels 1.000 m, more than the tank's 0.3048 m: slow it or shorten it"));
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(!session()->isTowing());
        controls->setTow(0.1, 1.0);
        QCOMPARE(travel->text(), QString("Travels 0.100 m of the tank's 0.3048 m"));
        const double t0 = lastValue(session()->history(), "t_s");
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(session()->isTowing());
        QCOMPARE(button->text(), QString("Stop tow"));
        QVERIFY(!child<QWidget>(w_.get(), "towSpeed")->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!session()->isTowing(), 5000);  // after 1 s of samples
        QVERIFY(lastValue(session()->history(), "t_s") >= t0 + 1.0);
        QCOMPARE(button->text(), QString("Tow"));

        controls->setTow(0.05, 6.0);
        QVERIFY(controls->toggle());
        const QString folder = w_->recordingPanel()->baseFolder();
        w_->recordingPanel()->setBaseFolder(dir_.filePath("towed"));
        QVERIFY(w_->recordingPanel()->startRecording());
        const QString csv = session()->recordingCsv();
        QVERIFY(w_->recordingPanel()->stopRecording());
        w_->recordingPanel()->setBaseFolder(folder);
        QTest::keyClick(w_.get(), Qt::Key_Escape);
        QVERIFY(!session()->isTowing());
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(csv, &t, &e), qPrintable(e));
        QVERIFY2(t.meta.value("parameters").contains("\"tow_x_m_s\":0.05"), qPrintable(t.meta.value("parameters")));
    }

    // The tool bar and the menus offer what the panels offer, named as the panels name it.
    void theToolBarSaysWhatThePanelsSay()
    {
        auto* start = child<QAction>(w_.get(), "startAction");
        auto* record = child<QAction>(w_.get(), "recordAction");
        auto* tare = child<QAction>(w_.get(), "tareAction");
        session()->disconnectRig();
        QTRY_VERIFY(!start->isEnabled() && !record->isEnabled() && !tare->isEnabled());
        QVERIFY(!child<QPushButton>(w_.get(), "startFlappingButton")->isEnabled());
        QVERIFY(w_->rigPanel()->connectRig());
        QTRY_VERIFY(!session()->isTaring());
        QTRY_VERIFY(start->isEnabled() && record->isEnabled() && tare->isEnabled());
        QCOMPARE(start->text(), QString("Start flapping"));
        start->trigger();
        QVERIFY(session()->isFlapping());
        QTRY_COMPARE(start->text(), QString("Apply"));
        QCOMPARE(start->text(), child<QPushButton>(w_.get(), "startFlappingButton")->text());
        const QString folder = w_->recordingPanel()->baseFolder();
        w_->recordingPanel()->setBaseFolder(dir_.filePath("toolbar"));
        record->trigger();
        QVERIFY(session()->isRecording());
        QTRY_COMPARE(record->text(), QString("Stop recording"));
        record->trigger();
        QVERIFY(!session()->isRecording());
        QTRY_COMPARE(record->text(), QString("Record"));
        w_->recordingPanel()->setBaseFolder(folder);
        session()->stop();
        QTRY_COMPARE(start->text(), QString("Start flapping"));
    }

    // Opening a recording while the rig is live asks first: Cancel keeps the rig and the
    // recording going; Open stops the recording (every sample kept) and replays.
    void openingAReplayWhileLiveAsksFirst()
    {
        if (!session()->isConnected())
            QVERIFY(w_->rigPanel()->connectRig());
        QTRY_VERIFY(!session()->isTaring());
        const QString folder = w_->recordingPanel()->baseFolder();
        w_->recordingPanel()->setBaseFolder(dir_.filePath("live"));
        QVERIFY(w_->recordingPanel()->startRecording());
        const QString live_csv = session()->recordingCsv();
        auto answer = [](QMessageBox::StandardButton button, QString* text) {
            QTimer::singleShot(0, [button, text] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (!box) return;
                *text = box->text();
                box->button(button)->click();
            });
        };
        QString asked;
        answer(QMessageBox::Cancel, &asked);
        QVERIFY(!w_->recordingPanel()->openReplay(recorded_csv_));
        QVERIFY2(asked.contains("leaves the live rig") && asked.contains("recording in progress is stopped"), qPrintable(asked));
        QVERIFY(session()->isConnected() && session()->isRecording());
        answer(QMessageBox::Open, &asked);
        QVERIFY(w_->recordingPanel()->openReplay(recorded_csv_));
        QVERIFY(!session()->isConnected() && !session()->isRecording());
        QCOMPARE(session()->replayPath(), recorded_csv_);
        CsvTable t;
        QString e;
        QVERIFY2(CsvTable::read(live_csv, &t, &e), qPrintable(e));
        QVERIFY(t.rows() > 0);
        w_->recordingPanel()->setBaseFolder(folder);
        w_->activateWindow();  // the window's shortcuts again, now that the question is gone
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    }

    void escStopsAndCentresTheTail()
    {
        QVERIFY(w_->rigPanel()->connectRig());
        QTRY_VERIFY(!session()->isTaring());
        QVERIFY(w_->tailPanel()->start());
        QTRY_VERIFY(std::abs(lastValue(session()->history(), "theta_deg")) > 5.0);
        QVERIFY(w_->stopButton()->isVisible());
        QTest::keyClick(w_.get(), Qt::Key_Escape);
        QVERIFY(!session()->isFlapping());
        QTRY_COMPARE(lastValue(session()->history(), "a_deg"), 0.0);
        QCOMPARE(lastValue(session()->history(), "theta_deg"), 0.0);
        QTest::mouseClick(w_->stopButton(), Qt::LeftButton);  // the button does the same, harmlessly twice
        QVERIFY(!session()->isFlapping());
    }

    void disconnectingEndsTheRecordingWithEverySample()
    {
        QVERIFY(session()->isConnected());
        QVERIFY(w_->recordingPanel()->startRecording());
        QTRY_VERIFY(session()->recordedRows() >= 200);
        const QString csv = session()->recordingCsv();
        QTest::mouseClick(child<QPushButton>(w_.get(), "connectButton"), Qt::LeftButton);  // disconnect mid-recording
        QVERIFY(!session()->isRecording());
        CsvTable t;
        QString error;
        QVERIFY2(CsvTable::read(csv, &t, &error), qPrintable(error));
        QCOMPARE(t.rows(), std::size_t(session()->recordedRows()));
        const auto& ts = t.values("t_s");
        for (std::size_t i = 1; i < ts.size(); ++i)
            QVERIFY(std::abs(ts[i] - ts[i - 1] - 0.01) < 1e-6);  // no gap: every sample read is in the file
    }

    void remembersLayoutRigAndSettings()
    {
        child<QDockWidget>(w_.get(), "statsDock")->hide();
        w_->tailPanel()->setWaveform({40.0, 5.0, 1.0});
        w_->plotsPanel()->setWindowSeconds(30.0);
        w_->saveSettings();
        child<QDockWidget>(w_.get(), "statsDock")->show();
        MainWindow again(simOnly(), settings_.get(), language_.get());
        QCOMPARE(again.rigPanel()->simSpeed(), 20.0);
        QCOMPARE(again.tailPanel()->waveform().a_deg, 40.0);
        QCOMPARE(again.tailPanel()->waveform().b_deg, 5.0);
        QCOMPARE(again.tailPanel()->waveform().f_hz, 1.0);
        QCOMPARE(again.plotsPanel()->windowSeconds(), 30.0);
        QCOMPARE(again.recordingPanel()->baseFolder(), dir_.filePath("sessions"));
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(child<QDockWidget>(&again, "statsDock")->isHidden());
        QVERIFY(child<QDockWidget>(&again, "rigDock")->isVisible());
    }

    void aboutNamesTheLibraryVersions()
    {
        const QString v = libraryVersions().join(' ');
        QVERIFY(v.contains("FinLab 0."));
        QVERIFY(v.contains(QStringLiteral("Qt %1").arg(qVersion())));
        QVERIFY(QRegularExpression("Eigen 3\\.[0-9]+\\.[0-9]+").match(v).hasMatch());
        QVERIFY(QRegularExpression("libmodbus 3\\.[0-9]+\\.[0-9]+").match(v).hasMatch());
    }

    // A sensor that was lost and came back is counted in the status bar, with its time away.
    void theStatusBarCountsSensorLosses()
    {
        StreamHealth h;
        h.gaps = 3;
        h.stalls = 1;
        QCOMPARE(SessionStatusBar::streamText(h), QString("frames lost 3 · CRC errors 0 · stalls 1"));
        h.sensor_losses = 2;
        h.sensor_out_s = 3.46;
        QCOMPARE(SessionStatusBar::streamText(h), QString("frames lost 3 · CRC errors 0 · stalls 1 · sensor lost 2× for 3.5 s"));
        // The window shows it for the session's rig (the simulated rig loses nothing).
        QVERIFY(w_->sessionStatusBar()->summary().contains(SessionStatusBar::streamText(session()->health())));
    }

    // Up to ten series (the tuning panel overlays a reference and every run) each have a colour
    // of their own; the chart's theme alone has five.
    void tenSeriesHaveTenColours()
    {
        PlotHistory history(QStringList{"t_s", "y0", "y1", "y2", "y3", "y4", "y5", "y6", "y7", "y8", "y9"});
        QList<SeriesSpec> specs;
        for (int i = 0; i < 10; ++i)
            specs.append({QStringLiteral("y%1").arg(i), QStringLiteral("series %1").arg(i)});
        PlotView plot;
        plot.setSource(&history, "t_s", specs);
        QSet<QRgb> colours;
        for (QAbstractSeries* series : plot.chart()->series())
            if (auto* line = qobject_cast<QLineSeries*>(series); line && !line->name().isEmpty())
                colours.insert(line->color().rgb());
        QCOMPARE(colours.size(), 10);
    }

    // A plot with nothing to show yet has an empty legend (the cursors' lines are not series to
    // the operator); once a source is set, its series and only those are in it.
    void theCursorLinesAreNeverInTheLegend()
    {
        auto visibleMarkers = [](const PlotView& plot) {
            QStringList names;
            for (QLegendMarker* m : plot.chart()->legend()->markers())
                if (m->isVisible())
                    names << m->label();
            return names;
        };
        PlotView plot;
        plot.resize(400, 300);
        plot.show();
        QCoreApplication::processEvents();
        QCOMPARE(visibleMarkers(plot), QStringList());
        PlotHistory history(QStringList{"t_s", "y"});
        plot.setSource(&history, "t_s", {{"y", "thrust"}});
        QCoreApplication::processEvents();
        QCOMPARE(visibleMarkers(plot), QStringList{"thrust"});
    }

    // A run page's plot starts at the run (setEarliestX), to the bit: with a 60 s window and a
    // run from 964.35 s, (964.35 + 60) - 60 rounds to just below 964.35.
    void aPlotStartsNoEarlierThanItsEarliestX()
    {
        PlotHistory history(QStringList{"t_s", "y"});
        for (int i = 0; i <= 100; ++i)
            history.append({900.0 + i * 0.65, 0.0});
        QVERIFY((964.35 + 60.0) - 60.0 < 964.35);
        PlotView plot;
        plot.setSource(&history, "t_s", {{"y", "y"}});
        plot.setWindowSeconds(60.0);
        plot.setEarliestX(964.35);
        plot.refresh();
        // Exact comparisons: QCOMPARE's fuzzy one for doubles would pass the rounded start.
        QVERIFY2(plot.visibleRange().first == 964.35, qPrintable(QString::number(plot.visibleRange().first, 'g', 17)));
        QVERIFY(plot.visibleRange().second == 964.35 + 60.0);
    }

    // A zero tick reads "0.00", never "-0.00": Qt Charts places tick i of [-0.1, 0.5] at
    // min + i·(max - min)/6, a rounding error below zero for i = 1, so the axis' lower end is
    // moved up by a few units in the last place. Checked with the formula Qt uses, on ranges
    // that give such a tick, for the charts of reports and the tuning panel and the live plots.
    void aZeroTickIsNotNegative()
    {
        auto negativeZeroTicks = [](const QValueAxis* axis) {
            int count = 0;
            const double spacing = (axis->max() - axis->min()) / (axis->tickCount() - 1);
            for (int i = 0; i < axis->tickCount(); ++i) {
                const double v = fixedTickValue(axis->min(), axis->max(), axis->tickCount(), i);
                count += std::signbit(v) && v > -1e-9 * spacing;
            }
            return count;
        };
        int plain_nice_numbers_wrong = 0;
        for (double low : {-0.02, -0.04, -0.07, -0.11, -0.3, -0.9, -1.7, -0.013}) {
            for (double high : {0.45, 0.27, 0.33, 1.3, 0.77, 2.9}) {
                QValueAxis plain, ours;
                plain.setRange(low, high);
                ours.setRange(low, high);
                plain.applyNiceNumbers();
                applyNiceTicks(&ours);
                plain_nice_numbers_wrong += negativeZeroTicks(&plain) > 0;
                QCOMPARE(negativeZeroTicks(&ours), 0);
                // The same round range, a tick at zero, the lower end a few units in the last place up.
                QCOMPARE(ours.tickCount(), plain.tickCount());  // both from Qt's default five
                const double step = (ours.max() - ours.min()) / (ours.tickCount() - 1);
                QVERIFY2(std::abs(ours.min() / step - std::round(ours.min() / step)) < 1e-6,
                         qPrintable(QStringLiteral("[%1, %2] in %3 ticks").arg(ours.min()).arg(ours.max()).arg(ours.tickCount())));
                QVERIFY(ours.max() == plain.max());
                QVERIFY(ours.min() >= plain.min() && ours.min() - plain.min() < 1e-15);
            }
        }
        QVERIFY2(plain_nice_numbers_wrong > 0, "no range here gives Qt's -0 tick: the test would not see the fault");
        // The ticks depend on the range only: Qt's applyNiceNumbers starts from the tick count a
        // previous call left; ours gives the same ticks whatever the axis held before.
        QValueAxis from_four, from_five;
        from_four.setTickCount(4);
        for (QValueAxis* axis : {&from_four, &from_five}) {
            axis->setRange(-7.0, 47.0);
            axis->applyNiceNumbers();
        }
        QVERIFY(from_four.tickCount() != from_five.tickCount());
        for (int before : {4, 5, 7, 11}) {
            QValueAxis axis;
            axis.setTickCount(before);
            axis.setRange(-7.0, 47.0);
            applyNiceTicks(&axis);
            const double step = (axis.max() - axis.min()) / (axis.tickCount() - 1);
            QVERIFY2(std::abs(axis.min() / step - std::round(axis.min() / step)) < 1e-6, qPrintable(QString::number(before)));
            QCOMPARE(axis.tickCount(), 5);
            QCOMPARE(axis.min(), -20.0);
            QCOMPARE(axis.max(), 60.0);
        }

        ChartData data;  // this one is [-0.2, 1] in 7 ticks, the second of them -2.8e-17 in Qt
        data.series.push_back({"force", {0, 1, 2}, {-0.02, 0.0, 0.77}, {}});
        DataChartView chart;
        chart.setData(data);
        const auto* chart_y = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Vertical).value(0));
        QVERIFY(chart_y && chart_y->min() < 0.0);
        QCOMPARE(negativeZeroTicks(chart_y), 0);

        PlotHistory history(QStringList{"t_s", "y"});
        for (int i = 0; i < 100; ++i)
            history.append({i * 0.01, i == 0 ? -0.09 : 0.4 * i / 99.0});
        PlotView plot;
        plot.setSource(&history, "t_s", {{"y", "y"}});
        plot.setWindowSeconds(0.0);
        plot.refresh();
        const auto* y = qobject_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).value(0));
        QVERIFY(y && y->min() < 0.0);
        QCOMPARE(negativeZeroTicks(y), 0);
    }

    // A short plot (the stepped input under a step response) asks for fewer ticks, so Qt Charts
    // has room to draw every label and zero is one of them; with five asked for, [-2, 42] was
    // -10 ... 50 in seven ticks, every other label hidden, 0 and 40 among them, and five ticks
    // 19 px apart are all drawn as "…". Checked on the labels drawn. A plot that grows is drawn
    // again with the ticks of its new height.
    void aShortPlotLabelsEveryTickAndZero()
    {
        PlotHistory history(QStringList{"t_s", "a_deg"});
        for (int i = 0; i <= 1000; ++i)
            history.append({i * 0.01, i < 500 ? 0.0 : 40.0});
        // The value axis' labels as drawn: text items left of the plot area, below its top.
        auto valueLabels = [](PlotView& plot) {
            QStringList labels;
            const QRectF area = plot.chart()->plotArea();
            for (QGraphicsItem* item : plot.scene()->items())
                if (auto* text = dynamic_cast<QGraphicsTextItem*>(item);
                    text && text->isVisible() && !text->toPlainText().isEmpty()) {
                    const QRectF r = text->sceneBoundingRect();
                    // Not the axis' title, which is drawn turned, further left.
                    if (r.right() <= area.left() + 1 && r.center().y() >= area.top() - 10
                        && r.center().y() <= area.bottom() + 10 && text->rotation() == 0.0)
                        labels << text->toPlainText();
                }
            return labels;
        };
        auto ticks = [](PlotView& plot) {
            return qobject_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).value(0))->tickCount();
        };
        for (int height : {500, 170, 140}) {
            PlotView plot;
            plot.resize(700, height);
            plot.setSource(&history, "t_s", {{"a_deg", "a_deg"}});
            plot.setWindowSeconds(0.0);
            plot.show();
            QVERIFY(QTest::qWaitForWindowExposed(&plot));
            plot.refresh();
            QTRY_COMPARE(valueLabels(plot).size(), ticks(plot));  // every tick labelled
            const QStringList labels = valueLabels(plot);
            qInfo("%d px: %s", height, qPrintable(labels.join(' ')));
            QVERIFY2(!labels.join(' ').contains(QChar(0x2026)), qPrintable(labels.join(' ')));
            QVERIFY2(labels.contains("0.0"), qPrintable(labels.join(' ')));
            if (height == 500) {
                QVERIFY(ticks(plot) >= 5);
            } else {
                QVERIFY(ticks(plot) <= 5);
                plot.resize(700, 500);
                QTRY_VERIFY(ticks(plot) >= 5);
                // Drawn with the new count too (a count set after the range was drawn stale).
                QTRY_COMPARE(valueLabels(plot).size(), ticks(plot));
            }
        }
    }

    // The sweep preview's a-f plane keeps the plan's bounds, with its ticks on round values
    // inside them: 0.5, 1.0 ... 2.5 Hz and 20, 30 ... 60 deg, not 0.4, 0.9, 1.5 ... and 15, 28, 40 ...
    void theScatterPlotsTicksAreRound()
    {
        ScatterView plane;
        plane.setRanges(0.4, 2.6, 15.0, 65.0);
        const auto* x = qobject_cast<QValueAxis*>(plane.chart()->axes(Qt::Horizontal).value(0));
        const auto* y = qobject_cast<QValueAxis*>(plane.chart()->axes(Qt::Vertical).value(0));
        QVERIFY(x && y);
        QCOMPARE(x->min(), 0.4);
        QCOMPARE(y->max(), 65.0);
        for (const auto* axis : {x, y}) {
            QCOMPARE(axis->tickType(), QValueAxis::TicksDynamic);
            QCOMPARE(axis->tickAnchor(), 0.0);
        }
        QCOMPARE(x->tickInterval(), 0.5);
        QCOMPARE(x->labelFormat(), QString("%.1f"));
        QCOMPARE(y->tickInterval(), 10.0);
        QCOMPARE(y->labelFormat(), QString("%.0f"));
        // Across zero, no "-0.0": Qt's walk of [-0.35, 0.35] in steps of 0.1 reaches -2.8e-17.
        QVERIFY(std::signbit(dynamicTickValue(-0.35, 0.0, 0.1, 3)));
        for (double low : {-0.35, -0.75, -0.45, -1.3, -0.035, -0.0007}) {
            ScatterView around_zero;
            around_zero.resize(700, 500);
            around_zero.setRanges(low, -low, low, -low);
            around_zero.show();
            QVERIFY(QTest::qWaitForWindowExposed(&around_zero));
            QStringList labels;
            QTRY_VERIFY((labels = drawnTexts(around_zero)).size() >= 6);
            QVERIFY2(!labels.filter(QRegularExpression("^-0(\\.0*)?$")).size() && labels.filter(QRegularExpression("^0(\\.0*)?$")).size() == 2,
                     qPrintable(QString::number(low) + ": " + labels.join(' ')));
        }
    }

    // The force vector's rings are labelled with what they are: each label, printed with the
    // axis' decimals, reads back as its ring's radius (a quarter of 0.1 printed "0.03" before),
    // with no decimal to spare; the outer ring holds the largest magnitude.
    void polarRingsAreLabelledExactly()
    {
        for (double r : {0.0, 0.004, 0.09, 0.1, 0.13, 0.3, 0.5, 0.77, 1.0, 1.9, 4.2, 7.0, 19.0, 33.0, 95.0}) {
            const PolarView::RingScale rings = PolarView::ringScale(r);
            QVERIFY(rings.top >= r);
            QVERIFY(rings.ticks >= 5 && rings.ticks <= 6);
            bool every_last_decimal_zero = true;
            for (int i = 0; i < rings.ticks; ++i) {
                const double radius = fixedTickValue(0.0, rings.top, rings.ticks, i);
                const QString label = QString::asprintf(qPrintable(QStringLiteral("%.%1f").arg(rings.decimals)), radius);
                QVERIFY2(std::abs(label.toDouble() - radius) < 1e-9 * rings.top,
                         qPrintable(QStringLiteral("r %1: ring %2 labelled %3").arg(r).arg(radius).arg(label)));
                every_last_decimal_zero = every_last_decimal_zero && label.endsWith('0');
            }
            QVERIFY2(rings.decimals == 0 || !every_last_decimal_zero, qPrintable(QStringLiteral("r %1: a decimal too many").arg(r)));
        }
        QCOMPARE(PolarView::ringScale(0.09).top, 0.1);
        QCOMPARE(PolarView::ringScale(0.09).decimals, 2);
        QCOMPARE(PolarView::ringScale(0.77).top, 1.0);
        QCOMPARE(PolarView::ringScale(0.77).decimals, 1);
    }

    // The live plots do not draw a line across a hole in the samples (a tare, an outage): each
    // run of samples is its own line of the series' colour, one legend entry per series; the
    // points drawn are the same as without the break, and a plot not asked to break joins them.
    void linesBreakWhereTheSamplesStop()
    {
        PlotHistory history(QStringList{"t_s", "y"});
        for (int i = 0; i < 1000; ++i)
            history.append({i < 500 ? i * 0.01 : i * 0.01 + 2.0, std::sin(i * 0.1)});  // 2 s away at 5 s
        PlotView live, joined;
        live.setGapSeconds(kSampleGapS);
        for (PlotView* plot : {&live, &joined}) {
            plot->setSource(&history, "t_s", {{"y", "y"}});
            plot->setWindowSeconds(0.0);
            plot->resize(800, 400);
            plot->show();
            plot->refresh();
        }
        QCOMPARE(live.drawnRunCounts(), QList<qsizetype>{2});
        QCOMPARE(joined.drawnRunCounts(), QList<qsizetype>{1});
        QCOMPARE(live.drawnPointCounts(), joined.drawnPointCounts());
        QList<QLineSeries*> lines;
        for (QAbstractSeries* series : live.chart()->series())
            if (auto* line = qobject_cast<QLineSeries*>(series); line && line->name() == "y")
                lines.append(line);
        QCOMPARE(lines.size(), 2);
        QCOMPARE(lines[0]->color(), lines[1]->color());
        QCOMPARE(lines[0]->at(lines[0]->count() - 1).x(), 4.99);
        QCOMPARE(lines[1]->at(0).x(), 7.0);
        QVERIFY(live.chart()->legend()->markers(lines[0]).value(0)->isVisible());
        QVERIFY(!live.chart()->legend()->markers(lines[1]).value(0)->isVisible());
        // Once the hole scrolls out of the window, one line again (the second run emptied).
        live.setWindowSeconds(2.0);
        live.refresh();
        QCOMPARE(live.drawnRunCounts(), QList<qsizetype>{1});
        QCOMPARE(lines[1]->count(), qsizetype(0));

        // A report's chart breaks at the runs its trace names, in the series' colour.
        ChartData data;
        data.series.push_back({"forward", {0, 1, 2, 5, 6}, {1, 2, 3, 4, 5}, {3}});
        data.series.push_back({"lateral", {0, 1, 2, 5, 6}, {0, 0, 0, 0, 0}, {}});
        DataChartView chart;
        chart.setData(data);
        QList<QLineSeries*> forward;
        for (QAbstractSeries* series : chart.chart()->series())
            if (auto* line = qobject_cast<QLineSeries*>(series); line && line->name() == "forward")
                forward.append(line);
        QCOMPARE(forward.size(), 2);
        QCOMPARE(forward[0]->points(), (QList<QPointF>{{0, 1}, {1, 2}, {2, 3}}));
        QCOMPARE(forward[1]->points(), (QList<QPointF>{{5, 4}, {6, 5}}));
        QCOMPARE(forward[1]->color(), forward[0]->color());
        QCOMPARE(chart.chart()->series().size(), 3);
        QVERIFY(!chart.chart()->legend()->markers(forward[1]).value(0)->isVisible());
        // The break takes no colour from the series after it: lateral's is the one it has
        // without the break.
        auto colourOf = [](const DataChartView& v, const QString& name) {
            for (QAbstractSeries* series : v.chart()->series())
                if (auto* line = qobject_cast<QLineSeries*>(series); line && line->name() == name)
                    return line->color();
            return QColor();
        };
        ChartData unbroken = data;
        unbroken.series[0].run_starts.clear();
        DataChartView plain;
        plain.setData(unbroken);
        QCOMPARE(colourOf(chart, "lateral"), colourOf(plain, "lateral"));
        QVERIFY(colourOf(chart, "lateral") != colourOf(chart, "forward"));
    }

    void cleanupTestCase()
    {
        w_->close();  // centres and disconnects
        QVERIFY(!session()->isConnected());
        w_.reset();
    }
};

QTEST_MAIN(TestGui)
#include "tst_gui.moc"
