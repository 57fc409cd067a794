// The experiment wizards walked end to end on the simulated rig in virtual time: the numbers they
// show (test count, heatmap cells, table, best regime, step levels, follow correlations) equal
// the core's for the same plan and seed, the session folders are the ones the commands write
// (and resume each other), abort centres the tail, a resumed GUI sweep equals an uninterrupted
// one, and a bad plan is refused with the field and the reason.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QLockFile>
#include <QMenuBar>
#include <QSettings>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "experiments/session_metadata.h"
#include "experiments/sweep_job.h"
#include "experiments/sweep_session.h"
#include "io/csv_table.h"
#include "plot/plot_view.h"
#include "plot/scatter_view.h"
#include "rig/pipeline.h"
#include "rig/sim/sim_rig.h"
#include "session/rig_session.h"
#include "support/analysis_sessions.h"
#include "support/outage_rig.h"
#include "language.h"
#include "main_window.h"
#include "recording_panel.h"
#include "sessions/sessions_browser.h"
#include "sessions/sessions_window.h"
#include "wizards/experiments_menu.h"
#include "wizards/heatmap_view.h"
#include "wizards/profile_params_page.h"
#include "wizards/profile_result_page.h"
#include "wizards/profile_run_page.h"
#include "wizards/profile_wizard.h"
#include "wizards/sweep_plan_page.h"
#include "wizards/sweep_preview_page.h"
#include "wizards/sweep_results_page.h"
#include "wizards/sweep_run_page.h"
#include "wizards/sweep_wizard.h"

using namespace finlab;
using namespace finlab::ui;
using namespace finlab::testing;

namespace {
constexpr int kRunTimeoutMs = 60000;

// 2 amplitudes x 2 offsets x 3 frequencies, all inside the limits, a few cycles each: a quick
// sweep with a best regime.
void enterSmallPlan(SweepPlanPage* page)
{
    const double values[3][3] = {{30, 50, 20}, {0, 10, 10}, {1.0, 1.6, 0.3}};
    page->presetBox()->setCurrentIndex(0);
    page->strategyBox()->setCurrentIndex(0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            page->rangeBox(r, c)->setValue(values[r][c]);
    page->cyclesBox()->setValue(3);
    page->settlingBox()->setValue(2);
    page->minSettlingBox()->setValue(1.0);
    page->tareBox()->setValue(1.0);
}

SweepPlan smallPlan(const RigLimits& limits)
{
    SweepPlan plan;
    plan.a = {30, 50, 20};
    plan.b = {0, 10, 10};
    plan.f = {1.0, 1.6, 0.3};
    plan.cycles_per_test = 3;
    plan.settling_cycles = 2;
    plan.min_settling_s = 1.0;
    plan.limits = limits;
    return plan;
}

std::vector<TestResult> readResults(const QString& dir)
{
    SweepSession s;
    QString error;
    if (!s.resume(dir, &error))
        qWarning() << error;
    s.close(&error);
    return s.completed();
}

// The tare a run used, from its samples CSV's header (8 significant digits).
TareOffsets readTare(const QString& csv_path)
{
    CsvTable t;
    QString error;
    if (!CsvTable::read(csv_path, &t, &error))
        qWarning() << error;
    const QStringList parts = t.meta.value("tare_offsets").split(' ');
    TareOffsets tare;
    for (int i = 0; i < 6 && i < parts.size(); ++i)
        tare.offset[i] = parts[i].toDouble();
    tare.valid = true;
    return tare;
}

// The same plan headless: a fresh simulated rig with the same seed, the core's SweepJob, with the
// given tare (the noise of a tare depends on what the rig did before; the tests' noise does not:
// the simulator reseeds it from the seed and the test's index).
std::vector<TestResult> runHeadless(const SweepPlan& plan, const SimRigConfig& sim, const QString& dir, const TareOffsets& tare)
{
    SimRig rig(sim);
    QString error;
    rig.open(&error);
    ForceMapping mapping;
    mapping.bar_length_m = sim.sensor.bar_length_m;
    AcquisitionPipeline pipeline(mapping, tare);
    AcquisitionLoop loop(rig, pipeline);
    SweepSession session;
    session.create(dir, sweepSessionMetadata(rig.metadata(), rigOptionsRecord(RigSpec{}, rig.metadata(), mapping, rig.limits()),
                                             plan, 0.0), &error);
    SweepJob job(session, plan, {0.0, false, false});
    if (!job.run(loop, nullptr, &error))
        qWarning() << error;
    rig.close();
    return session.completed();
}

void compareResults(const std::vector<TestResult>& a, const std::vector<TestResult>& b, double tolerance)
{
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].waveform.a_deg, b[i].waveform.a_deg);
        QCOMPARE(a[i].waveform.b_deg, b[i].waveform.b_deg);
        QCOMPARE(a[i].waveform.f_hz, b[i].waveform.f_hz);
        QVERIFY2(std::abs(a[i].forward_N - b[i].forward_N) <= tolerance,
                 qPrintable(QStringLiteral("test %1: forward %2 vs %3").arg(i).arg(a[i].forward_N, 0, 'g', 12).arg(b[i].forward_N, 0, 'g', 12)));
        QVERIFY2(std::abs(a[i].lateral_N - b[i].lateral_N) <= tolerance,
                 qPrintable(QStringLiteral("test %1: lateral %2 vs %3").arg(i).arg(a[i].lateral_N, 0, 'g', 12).arg(b[i].lateral_N, 0, 'g', 12)));
    }
}

// The samples of a run folder as the meters saw them (the columns the recorder wrote).
std::vector<ProcessedSample> readSamples(const QString& csv_path)
{
    CsvTable t;
    QString error;
    if (!CsvTable::read(csv_path, &t, &error))
        qWarning() << error;
    const auto& c_t = t.values("t_s");
    const auto& c_a = t.values("a_deg");
    const auto& c_b = t.values("b_deg");
    const auto& c_f = t.values("f_Hz");
    const auto& c_fc = t.values("forward_cycle_N");
    const auto& c_lc = t.values("lateral_cycle_N");
    std::vector<ProcessedSample> out(t.rows());
    for (std::size_t i = 0; i < t.rows(); ++i) {
        out[i].raw.t_s = c_t[i];
        out[i].raw.waveform = TailWaveform{c_a[i], c_b[i], c_f[i]};
        out[i].forward_cycle_N = c_fc[i];
        out[i].lateral_cycle_N = c_lc[i];
    }
    return out;
}

// Next until the run page, waiting for the run to end.
bool runWizardSweep(SweepWizard& wizard)
{
    wizard.next();  // plan -> preview
    if (wizard.currentId() != SweepWizard::Preview)
        return false;
    QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
    wizard.next();  // preview -> run (starts)
    if (wizard.currentId() != SweepWizard::Run)
        return false;
    return ended.wait(kRunTimeoutMs) || ended.count() > 0;
}

// Simulated rigs behind a sensor lost when the test says (OutageRig::loseAfterTareStarts), until release().
RigFactory outageRigFactory(OutageRig** rig)
{
    return [rig](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
        auto r = std::make_unique<OutageRig>(sim, std::numeric_limits<double>::infinity(), 1000000);
        *rig = r.get();
        return r;
    };
}

// Enters the small plan into `wizard`, writing to `dir`, and starts it at twenty times real time
// (in virtual time the whole sweep is over before the window sees its first progress), waiting
// until `tests` tests are done or the run has ended (`ended`, the run page's runEnded).
bool startSmallSweepInRealTime(RigSession& session, SweepWizard& wizard, const QString& dir, const QSignalSpy& ended,
                               std::size_t tests)
{
    wizard.show();
    enterSmallPlan(wizard.planPage());
    wizard.planPage()->folderEdit()->setText(dir);
    session.setSimSpeed(20.0);
    wizard.next();  // plan -> preview
    wizard.next();  // preview -> run (starts)
    if (wizard.currentId() != SweepWizard::Run) {
        qWarning("the wizard is on page %d, not the run page", wizard.currentId());
        return false;
    }
    return QTest::qWaitFor([&] { return wizard.runPage()->completedTests() >= tests || ended.count() > 0; }, kRunTimeoutMs);
}
}  // namespace

class TestGuiWizards : public QObject {
    Q_OBJECT
private:
    QTemporaryDir tmp_;
    SimRigConfig sim_;  // virtual time, seed 1

    // Connected without a tare at twenty times real time: the OutageRig has no virtual-time switch.
    bool connectInRealTime(RigSession& session)
    {
        SimRigConfig sim = sim_;
        sim.speed = 20.0;
        QString error;
        const bool ok = session.connectRig(RigSpec{}, sim, &error, 0.0);
        if (!ok)
            qWarning() << error;
        return ok;
    }

    bool connect(RigSession& session)
    {
        QString error;
        const bool ok = session.connectRig(RigSpec{}, sim_, &error, 0.5);
        if (!ok)
            qWarning() << error;
        return ok && QTest::qWaitFor([&] { return !session.isTaring(); }, 10000);
    }

private slots:
    void sweepWizardShowsWhatTheCoreMeasures()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const QString dir = tmp_.filePath("gui_sweep");
        SweepWizard wizard(&session, dir);
        wizard.show();
        enterSmallPlan(wizard.planPage());
        wizard.planPage()->folderEdit()->setText(dir);
        const SweepPlan plan = smallPlan(session.limits());

        // Preview: the core's grid and estimate; a chart per offset with its planned tests.
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Preview));
        QCOMPARE(wizard.previewPage()->plannedTests(), plan.gridPoints().size());
        QCOMPARE(plan.gridPoints().size(), std::size_t(12));
        QCOMPARE(wizard.previewPage()->estimatedS(), estimatedTimeLeftS(plan, makeDesign(plan)->outlook({})));
        QCOMPARE(wizard.previewPage()->charts()->count(), 2);
        auto* chart = qobject_cast<ScatterView*>(wizard.previewPage()->charts()->widget(0));
        QVERIFY(chart);
        QCOMPARE(chart->pointCount(), qsizetype(6));

        QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Run));
        QVERIFY(ended.wait(kRunTimeoutMs));
        QCOMPARE(ended.at(0).at(0).toBool(), true);
        QVERIFY(wizard.runPage()->isComplete());
        QCOMPARE(wizard.runPage()->progressBar()->value(), 12);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Results));

        // The session on disk is the core's record; what the page shows equals it.
        const std::vector<TestResult> results = readResults(dir);
        QCOMPARE(results.size(), std::size_t(12));
        QVERIFY(QFile::exists(dir + "/summary.json"));
        QVERIFY(QFile::exists(dir + "/samples.csv"));
        CsvTable csv;
        QString error;
        QVERIFY2(CsvTable::read(dir + "/results.csv", &csv, &error), qPrintable(error));
        SweepResultsPage* page = wizard.resultsPage();
        QCOMPARE(page->table()->rowCount(), 12);
        const int fwd = csv.column("forward_N");
        QVERIFY(fwd >= 0);
        // Headers an operator reads, one per results column, the CSV's name in the tooltip.
        QCOMPARE(SweepResultsPage::columnHeaders().size(), resultCsvColumns().size());
        QCOMPARE(page->table()->horizontalHeaderItem(fwd)->text(), QString("Forward (N)"));
        QVERIFY(page->table()->horizontalHeaderItem(fwd)->toolTip().contains("\"forward_N\""));
        QCOMPARE(page->table()->horizontalHeaderItem(csv.column("lateral_sd_N"))->text(), QString("Side SD (N)"));
        for (int row = 0; row < 12; ++row) {
            QCOMPARE(page->table()->item(row, fwd)->data(Qt::UserRole).toDouble(), results[row].forward_N);
            QCOMPARE(csv.values("forward_N")[row], results[row].forward_N);
            // Shown at fixed decimals by unit, so a column lines up by its decimal point.
            QCOMPARE(page->table()->item(row, fwd)->text(), QString::number(results[row].forward_N, 'f', 4));
            QCOMPARE(page->table()->item(row, csv.column("f_Hz"))->text(), QString::number(results[row].waveform.f_hz, 'f', 2));
        }
        QCOMPARE(SweepResultsPage::cellText("angle_deg", -176.1034), QString("-176.1"));
        QCOMPARE(SweepResultsPage::cellText("samples", 833), QString("833"));
        QCOMPARE(SweepResultsPage::cellText("lateral_N", NAN), QString("–"));
        QCOMPARE(SweepResultsPage::cellText("lateral_N", -3e-5), QString("0.0000"));
        QCOMPARE(SweepResultsPage::cellText("angle_deg", -0.04), QString("0.0"));
        const SweepSummary core = analyseSweep(results);
        QCOMPARE(wizard.state().summary.best.index, core.best.index);
        QCOMPARE(wizard.state().summary.best.forward_N, core.best.forward_N);
        QVERIFY(page->summaryLabel()->text().contains(QString::number(core.best.forward_N, 'f', 4)));
        // The map shows the best regime's offset, marks it, and every cell is its test's mean.
        QCOMPARE(page->offsetBox()->currentData().toDouble(), core.best.waveform.b_deg);
        QCOMPARE(page->forwardMap()->marker().value(), QPointF(core.best.waveform.f_hz, core.best.waveform.a_deg));
        for (double b : {0.0, 10.0}) {
            page->showOffset(b);
            int cells = 0;
            for (const TestResult& r : results)
                if (r.waveform.b_deg == b) {
                    QCOMPARE(page->forwardMap()->valueAt(r.waveform.f_hz, r.waveform.a_deg).value(), r.forward_N);
                    QCOMPARE(page->lateralMap()->valueAt(r.waveform.f_hz, r.waveform.a_deg).value(), r.lateral_N);
                    ++cells;
                }
            QCOMPARE(page->forwardMap()->cells().size(), std::size_t(cells));
        }
        // Exports: the results CSV has every test, the heatmaps are images.
        QVERIFY2(page->exportResultsCsv(tmp_.filePath("export.csv"), &error), qPrintable(error));
        CsvTable exported;
        QVERIFY(CsvTable::read(tmp_.filePath("export.csv"), &exported, &error));
        QCOMPARE(exported.rows(), std::size_t(12));
        QVERIFY2(page->exportHeatmaps(tmp_.filePath("map.png"), QSize(800, 600), &error), qPrintable(error));
        QVERIFY(QImage(tmp_.filePath("map_forward.png")).width() == 800);
        QVERIFY2(page->exportHeatmaps(tmp_.filePath("map.svg"), QSize(800, 600), &error), qPrintable(error));
        QVERIFY(QFileInfo(tmp_.filePath("map_lateral.svg")).size() > 1000);

        // The same plan and seed headless, through the core alone.
        const std::vector<TestResult> headless = runHeadless(plan, sim_, tmp_.filePath("headless_sweep"), readTare(dir + "/samples.csv"));
        compareResults(results, headless, 1e-6);  // the tare travels with 8 significant digits
        session.disconnectRig();
    }

    void badPlanInputIsRefusedWithTheReason()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const QString dir = tmp_.filePath("refused");
        SweepWizard wizard(&session, dir);
        wizard.show();
        // The adaptive design's fields apply to the adaptive strategy only, from the start.
        QCOMPARE(wizard.planPage()->strategyBox()->currentData().toString(), QString("grid"));
        QVERIFY(!wizard.planPage()->adaptiveGroup()->isEnabled());
        wizard.planPage()->strategyBox()->setCurrentIndex(1);
        QVERIFY(wizard.planPage()->adaptiveGroup()->isEnabled());
        enterSmallPlan(wizard.planPage());
        QVERIFY(!wizard.planPage()->adaptiveGroup()->isEnabled());
        wizard.planPage()->rangeBox(0, 1)->setValue(70.0);  // a up to 70 deg: beyond a <= 60
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Plan));
        QString text = wizard.planPage()->errorLabel()->text();
        QVERIFY2(text.contains("a_deg.to") && text.contains("70") && text.contains("60"), qPrintable(text));
        wizard.planPage()->rangeBox(0, 1)->setValue(60.0);
        wizard.planPage()->rangeBox(2, 2)->setValue(0.0);  // f step 0
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Plan));
        text = wizard.planPage()->errorLabel()->text();
        QVERIFY2(text.contains("f_Hz.step") && text.contains("greater than 0"), qPrintable(text));
        wizard.planPage()->rangeBox(2, 2)->setValue(0.4);
        wizard.planPage()->cyclesBox()->setValue(0);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Plan));
        QVERIFY2(wizard.planPage()->errorLabel()->text().contains("cycles_per_test"),
                 qPrintable(wizard.planPage()->errorLabel()->text()));
        QVERIFY(!QFileInfo::exists(dir));  // nothing was created
        // Fixed, it goes on.
        wizard.planPage()->cyclesBox()->setValue(3);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Preview));
        session.disconnectRig();
    }

    void abortCentresTheTailAndResumeCompletesTheSweepAsIfUninterrupted()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const QString dir = tmp_.filePath("interrupted");
        {
            SweepWizard wizard(&session, dir);
            QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
            // Twenty times real time until the abort, so that it lands mid-sweep.
            QVERIFY(startSmallSweepInRealTime(session, wizard, dir, ended, 4));
            QTest::mouseClick(wizard.runPage()->abortButton(), Qt::LeftButton);
            QVERIFY(ended.wait(kRunTimeoutMs) || ended.count() > 0);
            session.setSimSpeed(0.0);
            QCOMPARE(ended.at(0).at(0).toBool(), false);
            QVERIFY(!wizard.runPage()->isComplete());
            QVERIFY(!wizard.runPage()->abortButton()->isEnabled());
            QVERIFY2(wizard.runPage()->statusLabel()->text().contains("Interrupted"),
                     qPrintable(wizard.runPage()->statusLabel()->text()));
            // The tail is centred: the samples after the run command theta = 0 with no stroke.
            const std::size_t rows = session.history().rows();
            QVERIFY(QTest::qWaitFor([&] { return session.history().rows() > rows + 50; }, 5000));
            const PlotHistory& h = session.history();
            QCOMPARE(h.values(h.column("theta_deg")).back(), 0.0);
            QCOMPARE(h.values(h.column("a_deg")).back(), 0.0);
        }
        const std::size_t kept = readResults(dir).size();
        QVERIFY2(kept >= 4 && kept < 12, qPrintable(QString::number(kept)));

        QString error;
        {
            // A session from another rig (seed) is refused with the reason.
            session.disconnectRig();
            SimRigConfig other = sim_;
            other.seed = 2;
            QVERIFY(session.connectRig(RigSpec{}, other, &error, 0.0));
            SweepWizard refused(&session, dir);
            QVERIFY(!refused.openForResume(dir, &error));
            QVERIFY2(error.contains("seed"), qPrintable(error));
            session.disconnectRig();
            QVERIFY(connect(session));
        }

        // Resume it from the folder, as Experiments > Resume a session… does.
        SweepWizard wizard(&session, dir);
        QVERIFY2(wizard.openForResume(dir, &error), qPrintable(error));
        wizard.show();
        QCOMPARE(wizard.state().done.size(), kept);
        QVERIFY(runWizardSweep(wizard));
        QVERIFY(wizard.runPage()->isComplete());
        QCOMPARE(wizard.previewPage()->plannedTests(), std::size_t(12));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Results));
        QCOMPARE(wizard.resultsPage()->table()->rowCount(), 12);
        const std::vector<TestResult> resumed = readResults(dir);
        QVERIFY(QFile::exists(dir + "/samples.2.csv"));

        // An uninterrupted run of the same plan and seed, in virtual time, with the resumed part's
        // tare (a resume tares again, as `finlab sweep --resume` does). The resumed tests equal it
        // (the warm-up replays leave no trace of what ran before); the ones before the abort ran
        // in real time, where a command lands a few samples later: they agree statistically.
        const std::vector<TestResult> whole = runHeadless(smallPlan(session.limits()), sim_, tmp_.filePath("whole"),
                                                          readTare(dir + "/samples.2.csv"));
        QCOMPARE(resumed.size(), whole.size());
        compareResults({resumed.begin() + kept, resumed.end()}, {whole.begin() + kept, whole.end()}, 1e-6);
        const std::vector<TestResult> before = runHeadless(smallPlan(session.limits()), sim_, tmp_.filePath("before"),
                                                           readTare(dir + "/samples.csv"));
        for (std::size_t i = 0; i < kept; ++i)
            QVERIFY2(std::abs(resumed[i].forward_N - before[i].forward_N) < 0.1 * std::abs(before[i].forward_N) + 0.01,
                     qPrintable(QStringLiteral("test %1: %2 vs %3").arg(i).arg(resumed[i].forward_N).arg(before[i].forward_N)));
        QCOMPARE(wizard.state().summary.best.index, analyseSweep(whole).best.index);

        // Now complete: nothing is left to resume; the wizard refuses (the menu opens the results
        // instead) and leaves the folder as it was.
        QVERIFY(SweepSession::isComplete(dir));
        QFile meta(dir + "/metadata.json");
        QVERIFY(meta.open(QIODevice::ReadOnly));
        const QByteArray meta_before = meta.readAll();
        meta.close();
        SweepWizard again(&session, dir);
        QVERIFY(!again.openForResume(dir, &error));
        QVERIFY2(error.contains("is complete (12 tests): nothing is left to resume"), qPrintable(error));
        QVERIFY(meta.open(QIODevice::ReadOnly));
        QCOMPARE(meta.readAll(), meta_before);

        session.disconnectRig();
    }

    void pauseCentresTheTailAndResumeFinishesTheSweep()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const QString dir = tmp_.filePath("paused");
        SweepWizard wizard(&session, dir);
        QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
        QVERIFY(startSmallSweepInRealTime(session, wizard, dir, ended, 2));
        QVERIFY(ended.isEmpty());
        QTest::mouseClick(wizard.runPage()->pauseButton(), Qt::LeftButton);
        QCOMPARE(wizard.runPage()->pauseButton()->text(), QString("Resume"));
        // Paused: the tail is centred (theta 0, no stroke commanded) while the samples go on.
        const PlotHistory& h = session.history();
        QVERIFY(QTest::qWaitFor([&] { return h.rows() > 0 && h.values(h.column("a_deg")).back() == 0.0; }, 10000));
        const std::size_t rows = h.rows();
        QVERIFY(QTest::qWaitFor([&] { return h.rows() > rows + 30; }, 10000));
        QCOMPARE(h.values(h.column("theta_deg")).back(), 0.0);
        {
            // One experiment at a time: a second wizard is refused before it creates anything.
            SweepWizard second(&session, tmp_.filePath("second"));
            second.show();
            enterSmallPlan(second.planPage());
            second.planPage()->folderEdit()->setText(tmp_.filePath("second"));
            second.next();
            QCOMPARE(second.currentId(), int(SweepWizard::Plan));
            QVERIFY2(second.planPage()->errorLabel()->text().contains("Another experiment is running"),
                     qPrintable(second.planPage()->errorLabel()->text()));
            QVERIFY(!QFileInfo::exists(tmp_.filePath("second")));
        }
        const std::size_t done_paused = readResults(dir).size();
        QTest::qWait(300);
        QCOMPARE(readResults(dir).size(), done_paused);  // no test completes while paused
        session.setSimSpeed(0.0);
        QTest::mouseClick(wizard.runPage()->pauseButton(), Qt::LeftButton);
        QVERIFY(ended.wait(kRunTimeoutMs) || ended.count() > 0);
        QCOMPARE(ended.at(0).at(0).toBool(), true);
        wizard.next();
        QCOMPARE(wizard.resultsPage()->table()->rowCount(), 12);
        QCOMPARE(readResults(dir).size(), std::size_t(12));
        session.disconnectRig();
    }

    // A sensor lost during the sweep's tare or one of its tests: the run page says what was lost
    // and what happens next, the tail is centred, and once the sensor is back the sweep ends with
    // every test.
    void theRunPageSaysWhenTheSweepWaitsForALostSensor()
    {
        struct Case {
            double lose_after_s;  // of rig time after the sweep's tare starts
            const char* says;
        };
        for (const Case& c : {Case{0.5, "the tare is taken again when it is back"},
                              Case{4.0, "the test in progress is run again when it is back"}}) {
            OutageRig* rig = nullptr;
            RigSession session(outageRigFactory(&rig));
            QVERIFY(connectInRealTime(session));
            const QString dir = tmp_.filePath(QString("outage_%1").arg(c.lose_after_s));
            SweepWizard wizard(&session, dir);
            QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
            wizard.show();
            enterSmallPlan(wizard.planPage());
            wizard.planPage()->folderEdit()->setText(dir);
            rig->loseAfterTareStarts(c.lose_after_s);
            wizard.next();
            wizard.next();
            QCOMPARE(wizard.currentId(), int(SweepWizard::Run));
            QLabel* status = wizard.runPage()->statusLabel();
            QVERIFY(QTest::qWaitFor([&] { return status->text().contains("lost a device"); }, 10000));
            QVERIFY2(status->text().contains("FT300 on /dev/test lost") && status->text().contains(c.says),
                     qPrintable(status->text()));
            QCOMPARE(rig->amplitudeDeg(), 0.0);
            QVERIFY2(wizard.runPage()->commandLabel()->text().contains("stays centred until the device is back"),
                     qPrintable(wizard.runPage()->commandLabel()->text()));
            QVERIFY(ended.isEmpty());
            rig->release();
            QVERIFY(QTest::qWaitFor([&] { return wizard.runPage()->commandLabel()->text().contains("a = "); }, 10000));
            QVERIFY(ended.wait(kRunTimeoutMs) || ended.count() > 0);
            QCOMPARE(ended.at(0).at(0).toBool(), true);
            QCOMPARE(readResults(dir).size(), std::size_t(12));
            QCOMPARE(rig->health().sensor_losses, quint64(1));
            session.disconnectRig();
        }
    }

    // The step wizard's tare waits a lost sensor out as well: the run page says so, and once the
    // sensor is back the tare is taken again and the step test records all its samples.
    void theStepWizardsTareWaitsForALostSensor()
    {
        OutageRig* rig = nullptr;
        RigSession session(outageRigFactory(&rig));
        QVERIFY(connectInRealTime(session));
        QString error;
        const QString dir = tmp_.filePath("step_outage");
        ProfileWizard wizard(ProfileWizard::Kind::Step, &session, dir);
        wizard.show();
        ProfileParamsPage* params = wizard.paramsPage();
        params->stepKindBox()->setCurrentIndex(0);
        params->stepBox(ProfileParamsPage::StepFrom)->setValue(20.0);
        params->stepBox(ProfileParamsPage::StepTo)->setValue(50.0);
        params->stepBox(ProfileParamsPage::StepPre)->setValue(1.0);
        params->stepBox(ProfileParamsPage::StepPost)->setValue(1.0);
        params->repeatsBox()->setValue(1);
        params->tareBox()->setValue(2.0);
        QSignalSpy ended(wizard.runPage(), &ProfileRunPage::runEnded);
        rig->loseAfterTareStarts(1.0);  // during the 2 s tare
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Run));
        QLabel* status = wizard.runPage()->statusLabel();
        QVERIFY(QTest::qWaitFor([&] { return status->text().contains("lost a device"); }, 10000));
        QVERIFY2(status->text().contains("the tare is taken again when it is back"), qPrintable(status->text()));
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        QVERIFY(ended.isEmpty());
        rig->release();
        QVERIFY(ended.wait(kRunTimeoutMs) || ended.count() > 0);
        QCOMPARE(ended.at(0).at(0).toBool(), true);
        CsvTable csv;
        QVERIFY2(CsvTable::read(dir + "/samples.csv", &csv, &error), qPrintable(error));
        QCOMPARE(csv.rows(), std::size_t(200));  // (1 + 1) s at 100 Hz
        session.disconnectRig();
    }

    // Abort in the step wizard's tare, while it waits for a lost sensor or while it tares: the run
    // ends at once as aborted, not failed, says nothing was recorded, writes no files and leaves
    // the tail centred.
    void abortingTheStepWizardsTareRecordsNothing_data()
    {
        QTest::addColumn<bool>("lost");
        QTest::newRow("waiting for the sensor") << true;
        QTest::newRow("taring") << false;
    }
    void abortingTheStepWizardsTareRecordsNothing()
    {
        QFETCH(bool, lost);
        OutageRig* rig = nullptr;
        RigSession session(outageRigFactory(&rig));
        QVERIFY(connectInRealTime(session));
        const QString dir = tmp_.filePath(lost ? "step_abort_waiting" : "step_abort_taring");
        ProfileWizard wizard(ProfileWizard::Kind::Step, &session, dir);
        wizard.show();
        wizard.paramsPage()->tareBox()->setValue(60.0);  // 3 s at twenty times real time
        QSignalSpy ended(wizard.runPage(), &ProfileRunPage::runEnded);
        if (lost)
            rig->loseAfterTareStarts(1.0);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Run));
        QLabel* status = wizard.runPage()->statusLabel();
        if (lost)
            QVERIFY(QTest::qWaitFor([&] { return status->text().contains("lost a device"); }, 10000));
        else
            QTest::qWait(300);
        QVERIFY(ended.isEmpty());
        QVERIFY(wizard.runPage()->abortButton()->isEnabled());
        QElapsedTimer clock;
        clock.start();
        wizard.runPage()->abortButton()->click();
        QVERIFY(ended.wait(5000) || ended.count() > 0);
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));  // not the wait, nor the tare
        QCOMPARE(ended.at(0).at(0).toBool(), false);
        QCOMPARE(status->text(), QStringLiteral("Aborted during the tare; nothing was recorded. The tail is centred."));
        QVERIFY(!QFile::exists(dir + "/samples.csv"));
        QVERIFY(!QFile::exists(dir + "/metadata.json"));
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        QVERIFY(!wizard.runPage()->isComplete());
        QVERIFY(!wizard.runPage()->abortButton()->isEnabled());
        rig->release();
        session.disconnectRig();
    }

    void theWindowAndTheCommandResumeEachOthersSweeps()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const SweepPlan plan = smallPlan(session.limits());
        QString error;

        // A sweep the window started and the operator aborted, finished by `finlab sweep --resume`.
        const QString gui_dir = tmp_.filePath("gui_then_cli");
        {
            SweepWizard wizard(&session, gui_dir);
            wizard.show();
            enterSmallPlan(wizard.planPage());
            wizard.planPage()->folderEdit()->setText(gui_dir);
            QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
            session.setSimSpeed(20.0);
            wizard.next();
            wizard.next();
            QVERIFY(QTest::qWaitFor([&] { return wizard.runPage()->completedTests() >= 2 || ended.count() > 0; }, kRunTimeoutMs));
            wizard.runPage()->abortRun();
            QVERIFY(ended.wait(kRunTimeoutMs) || ended.count() > 0);
            session.setSimSpeed(0.0);
        }
        const std::size_t kept = readResults(gui_dir).size();
        QVERIFY(kept >= 2 && kept < 12);
        QProcess cli;
        cli.start(FINLAB_BIN, {"sweep", "--out", gui_dir, "--resume"});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QVERIFY2(cli.readAllStandardOutput().contains(QStringLiteral("resuming plan custom (grid) in %1: %2 tests done").arg(gui_dir).arg(kept).toUtf8()),
                 "the command did not resume the window's session");
        QCOMPARE(readResults(gui_dir).size(), std::size_t(12));
        QVERIFY(QFile::exists(gui_dir + "/summary.json"));

        // A sweep `finlab sweep` started and that stopped after 5 tests (its journal cut there, as
        // a killed run leaves it), finished by the window.
        const QString cli_dir = tmp_.filePath("cli_then_gui");
        QVERIFY2(plan.save(tmp_.filePath("small.json"), &error), qPrintable(error));
        cli.start(FINLAB_BIN, {"sweep", "--plan", tmp_.filePath("small.json"), "--out", cli_dir, "--seed", "1"});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        const std::vector<TestResult> cli_whole = readResults(cli_dir);
        QCOMPARE(cli_whole.size(), std::size_t(12));
        QFile journal(cli_dir + "/journal.jsonl");
        QVERIFY(journal.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = journal.readAll().split('\n');
        journal.close();
        QVERIFY(journal.open(QIODevice::WriteOnly | QIODevice::Truncate));
        for (int i = 0; i < 5; ++i)
            journal.write(lines[i] + '\n');
        journal.close();
        QFile::remove(cli_dir + "/summary.json");

        SweepWizard wizard(&session, cli_dir);
        QVERIFY2(wizard.openForResume(cli_dir, &error), qPrintable(error));
        wizard.show();
        QCOMPARE(wizard.state().done.size(), std::size_t(5));
        QVERIFY(runWizardSweep(wizard));
        QVERIFY(wizard.runPage()->isComplete());
        const std::vector<TestResult> finished = readResults(cli_dir);
        QCOMPARE(finished.size(), std::size_t(12));
        // The window's tests (after its own tare) against the command's whole run: the same
        // regimes; the forces differ by the two tares' offsets only.
        for (std::size_t i = 0; i < 12; ++i) {
            QCOMPARE(finished[i].waveform.a_deg, cli_whole[i].waveform.a_deg);
            QCOMPARE(finished[i].waveform.f_hz, cli_whole[i].waveform.f_hz);
            QVERIFY(std::abs(finished[i].forward_N - cli_whole[i].forward_N) < 0.05);
        }
        QVERIFY(QFile::exists(cli_dir + "/summary.json"));
        session.disconnectRig();
    }

    // The wizards never write where another run writes: a folder that holds another session is
    // refused with the file found (the sweep's metadata.json would replace a step test's, and a
    // step test's a sweep's), one that a run (`finlab` or another window) holds by DIR.lock is
    // refused with the process, and a wizard holds the lock itself from its first page's Next,
    // then its run's job to the run's end (even when the window is closed mid-run), so the
    // command is refused meanwhile and the folder is free afterwards.
    void aWizardNeverWritesWhereAnotherRunWrites()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const auto write = [](const QString& path, const QByteArray& text) {
            QFile f(path);
            return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
        };
        const auto read = [](const QString& path) {
            QFile f(path);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(missing)");
        };
        const QString step_dir = tmp_.filePath("a_step_test");
        QVERIFY(QDir().mkpath(step_dir));
        QVERIFY(write(step_dir + "/metadata.json", "{\"command\": \"step\"}\n"));
        QVERIFY(write(step_dir + "/samples.csv", "# a step test\nt_s\n0\n"));
        {
            SweepWizard wizard(&session, step_dir);
            wizard.show();
            enterSmallPlan(wizard.planPage());
            wizard.next();
            QCOMPARE(wizard.currentId(), int(SweepWizard::Plan));
            QCOMPARE(wizard.planPage()->errorLabel()->text(),
                     QString("Folder: %1 already holds a session (metadata.json); choose another folder.")
                         .arg(QDir::toNativeSeparators(step_dir)));
            QVERIFY(!wizard.folderLock().isHeld());
        }
        QCOMPARE(read(step_dir + "/metadata.json"), QByteArray("{\"command\": \"step\"}\n"));
        QCOMPARE(read(step_dir + "/samples.csv"), QByteArray("# a step test\nt_s\n0\n"));
        QVERIFY(!QFile::exists(step_dir + "/results.csv"));

        // A sweep's folder, for a step test.
        const QString sweep_dir = tmp_.filePath("a_sweep");
        QVERIFY(QDir().mkpath(sweep_dir));
        QVERIFY(write(sweep_dir + "/metadata.json", "{\"plan\": {}}\n"));
        QVERIFY(write(sweep_dir + "/journal.jsonl", ""));
        {
            ProfileWizard wizard(ProfileWizard::Kind::Step, &session, sweep_dir);
            wizard.show();
            wizard.next();
            QCOMPARE(wizard.currentId(), int(ProfileWizard::Params));
            QCOMPARE(wizard.paramsPage()->errorLabel()->text(),
                     QString("Folder: %1 already holds a sweep; continue it with Experiments > Resume a session…, or "
                             "choose another folder.")
                         .arg(QDir::toNativeSeparators(sweep_dir)));
            QVERIFY(!wizard.folderLock().isHeld());
        }
        QCOMPARE(read(sweep_dir + "/metadata.json"), QByteArray("{\"plan\": {}}\n"));
        QVERIFY(!QFile::exists(sweep_dir + "/samples.csv"));

        // A folder another run holds: refused with its process, nothing made; taken once free.
        const QString busy = tmp_.filePath("busy_sweep");
        QLockFile other(busy + ".lock");
        QVERIFY(other.tryLock(0));
        SweepWizard wizard(&session, busy);
        wizard.show();
        enterSmallPlan(wizard.planPage());
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Plan));
        const QString text = wizard.planPage()->errorLabel()->text();
        QVERIFY2(text.startsWith(QString("Folder: %1 is being written by another ").arg(QDir::toNativeSeparators(busy))) &&
                     text.contains(QString("(process %1 on ").arg(QCoreApplication::applicationPid())),
                 qPrintable(text));
        QVERIFY(!QFileInfo::exists(busy));
        other.unlock();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Preview));
        QVERIFY(wizard.folderLock().isHeld());
        QProcess cli;
        cli.start(FINLAB_BIN, {"sweep", "--plan", "paper", "--out", busy});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 2);
        const QString refused = QString::fromUtf8(cli.readAllStandardError());
        QVERIFY2(refused.contains(QString("--out: %1 is being written by another ").arg(busy)), qPrintable(refused));
        QVERIFY(!QFile::exists(busy + "/metadata.json"));

        // Held by the run's job from its start to its end.
        session.setSimSpeed(1.0);  // real time: the job takes a sample's 10 ms to see a stop
        QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(SweepWizard::Run));
        QVERIFY(!wizard.folderLock().isHeld());  // the job's now
        QLockFile probe(busy + ".lock");
        QVERIFY(!probe.tryLock(0));
        wizard.runPage()->abortRun();
        QVERIFY(ended.wait(kRunTimeoutMs) || ended.count() > 0);
        QVERIFY(probe.tryLock(0));  // gone with the job, before the page heard the end
        probe.unlock();

        // A window closed mid-run (Experiments menu wizards are deleted on close) keeps the
        // folder's lock until its job has stopped writing.
        // At a fiftieth of real time a sample takes 0.5 s: the job is in its tare when the window
        // goes, and sees the stop only at its next sample.
        session.setSimSpeed(0.02);
        const QString closed = tmp_.filePath("closed_mid_run");
        auto* closing = new SweepWizard(&session, closed);
        closing->show();
        enterSmallPlan(closing->planPage());
        closing->next();
        closing->next();
        QCOMPARE(closing->currentId(), int(SweepWizard::Run));
        QVERIFY(session.isExperimentRunning());
        delete closing;  // asks the job to stop
        QLockFile closed_probe(closed + ".lock");
        QVERIFY(!closed_probe.tryLock(0));
        QVERIFY(QTest::qWaitFor([&] { return !session.isExperimentRunning(); }, kRunTimeoutMs));
        QVERIFY(closed_probe.tryLock(0));
        session.setSimSpeed(0.0);
        session.disconnectRig();
    }

    void stepWizardRecordsWhatFitStepReads()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const QString dir = tmp_.filePath("step");
        ProfileWizard wizard(ProfileWizard::Kind::Step, &session, dir);
        wizard.show();
        ProfileParamsPage* params = wizard.paramsPage();
        params->stepKindBox()->setCurrentIndex(0);  // amplitude steps
        params->stepBox(ProfileParamsPage::StepFrom)->setValue(20.0);
        params->stepBox(ProfileParamsPage::StepTo)->setValue(50.0);
        params->stepBox(ProfileParamsPage::StepPre)->setValue(4.0);
        params->stepBox(ProfileParamsPage::StepPost)->setValue(6.0);
        params->repeatsBox()->setValue(2);
        params->tareBox()->setValue(1.0);
        // Out of the limits first: refused with the rig's reason.
        params->stepBox(ProfileParamsPage::StepTo)->setValue(70.0);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Params));
        QVERIFY2(params->errorLabel()->text().contains("--to"), qPrintable(params->errorLabel()->text()));
        params->stepBox(ProfileParamsPage::StepTo)->setValue(50.0);

        QSignalSpy ended(wizard.runPage(), &ProfileRunPage::runEnded);
        QTRY_VERIFY_WITH_TIMEOUT(lastSampleTime(session.history()) > 1.0, 10000);  // the live view's samples
        const double before_run = lastSampleTime(session.history());
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Run));
        // The run page plots the run, not the live view before it.
        wizard.runPage()->livePlot()->refresh();
        QVERIFY2(wizard.runPage()->livePlot()->visibleRange().first >= before_run,
                 qPrintable(QString("from %1 s, the run from %2 s").arg(wizard.runPage()->livePlot()->visibleRange().first).arg(before_run)));
        QVERIFY(ended.wait(kRunTimeoutMs));
        QCOMPARE(ended.at(0).at(0).toBool(), true);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Result));

        // The folder `finlab step` writes: metadata with the parameters, samples with magnitude and angle.
        CsvTable csv;
        QString error;
        QVERIFY2(CsvTable::read(dir + "/samples.csv", &csv, &error), qPrintable(error));
        QVERIFY(csv.column("magnitude_cycle_N") >= 0 && csv.column("angle_cycle_deg") >= 0);
        QCOMPARE(csv.rows(), std::size_t(2000));  // 2 x (4 + 6) s at 100 Hz
        QCOMPARE(wizard.resultPage()->data().rows(), csv.rows());
        QCOMPARE(wizard.resultPage()->levelsTable()->rowCount(), 2);

        // The core's levels from the samples the run recorded (the CSV holds forces to the micronewton).
        StepLevelMeter meter(wizard.state().step);
        for (const ProcessedSample& x : readSamples(dir + "/samples.csv"))
            meter.consume(x);
        const std::vector<StepLevels> core = meter.levels();
        QCOMPARE(core.size(), std::size_t(2));
        for (int k = 0; k < 2; ++k) {
            const double shown_before = wizard.resultPage()->levelsTable()->item(k, 2)->data(Qt::UserRole).toDouble();
            const double shown_after = wizard.resultPage()->levelsTable()->item(k, 3)->data(Qt::UserRole).toDouble();
            QCOMPARE(wizard.resultPage()->levelsTable()->item(k, 3)->textAlignment(), int(Qt::AlignRight | Qt::AlignVCenter));
            QVERIFY2(std::abs(shown_before - core[k].magnitude_before_N) < 2e-6,
                     qPrintable(QStringLiteral("%1 vs %2").arg(shown_before).arg(core[k].magnitude_before_N)));
            QVERIFY2(std::abs(shown_after - core[k].magnitude_after_N) < 2e-6,
                     qPrintable(QStringLiteral("%1 vs %2").arg(shown_after).arg(core[k].magnitude_after_N)));
            QVERIFY(core[k].magnitude_after_N > core[k].magnitude_before_N);  // a larger stroke pushes harder
        }

        // `finlab fit-step --in` reads the wizard's folder.
        QProcess fit;
        fit.start(FINLAB_BIN, {"fit-step", "--in", dir + "/samples.csv", "--input", "a_deg", "--output",
                               "magnitude_cycle_N", "--json", tmp_.filePath("step_model.json")});
        QVERIFY(fit.waitForFinished(30000));
        QVERIFY2(fit.exitCode() == 0, fit.readAllStandardError().constData());
        QVERIFY(QFileInfo(tmp_.filePath("step_model.json")).size() > 0);
        session.disconnectRig();
    }

    void modulationWizardShowsMagnitudeAndAngle()
    {
        RigSession session(simFactory());
        QVERIFY(connect(session));
        const QString dir = tmp_.filePath("modulate");
        ProfileWizard wizard(ProfileWizard::Kind::Modulation, &session, dir);
        wizard.show();
        ProfileParamsPage* params = wizard.paramsPage();
        params->modulationKindBox()->setCurrentIndex(1);
        QMetaObject::invokeMethod(params->modulationKindBox(), "activated", Q_ARG(int, 1));
        params->modulationBox(ProfileParamsPage::ModDuration)->setValue(30.0);
        params->modulationBox(ProfileParamsPage::ModAMod)->setValue(0.05);
        params->modulationBox(ProfileParamsPage::ModBMod)->setValue(0.03);
        params->tareBox()->setValue(1.0);
        QSignalSpy ended(wizard.runPage(), &ProfileRunPage::runEnded);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Run));
        QVERIFY(ended.wait(kRunTimeoutMs));
        QCOMPARE(ended.at(0).at(0).toBool(), true);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ProfileWizard::Result));
        const ModulationProfile profile = wizard.state().modulation;
        QCOMPARE(profile.kind, ModulationProfile::Kind::AmplitudeOffset);
        QCOMPARE(profile.duration_s, 30.0);

        // The plots show the recorded magnitude and angle columns.
        QCOMPARE(wizard.resultPage()->magnitudePlot()->series().at(0).column, QString("magnitude_cycle_N"));
        QCOMPARE(wizard.resultPage()->anglePlot()->series().at(0).column, QString("angle_cycle_deg"));
        QCOMPARE(wizard.resultPage()->data().rows(), std::size_t(3000));

        // The core's follow correlations over the samples the run recorded.
        FollowMeter follow;
        for (const ProcessedSample& x : readSamples(dir + "/samples.csv"))
            follow.consume(x);
        QVERIFY2(std::abs(wizard.state().lateral_vs_b - follow.lateralVsB()) < 1e-5,
                 qPrintable(QStringLiteral("%1 vs %2").arg(wizard.state().lateral_vs_b).arg(follow.lateralVsB())));
        QVERIFY2(std::abs(wizard.state().forward_vs_a - follow.forwardVsA()) < 1e-5,
                 qPrintable(QStringLiteral("%1 vs %2").arg(wizard.state().forward_vs_a).arg(follow.forwardVsA())));
        QVERIFY(wizard.resultPage()->summaryLabel()->text().contains(QString::number(follow.lateralVsB(), 'f', 3)));
        session.disconnectRig();
    }

    void theWindowsExperimentsMenuOpensTheWizards()
    {
        QSettings settings(tmp_.filePath("finlab.ini"), QSettings::IniFormat);
        settings.setValue("record/folder", tmp_.filePath("sessions"));
        Language language;
        MainWindow window(simFactory(), &settings, &language);
        window.show();
        ExperimentsMenu* menu = window.experimentsMenu();
        QVERIFY(menu);
        QVERIFY(window.menuBar()->actions().contains(menu->menuAction()));
        QCOMPARE(menu->title(), QString("E&xperiments"));
        menu->sweepAction()->trigger();
        menu->stepAction()->trigger();
        menu->modulationAction()->trigger();
        auto* sweep = window.findChild<SweepWizard*>();
        QVERIFY(sweep && sweep->isVisible());
        // The new session goes under the sessions folder.
        QVERIFY(sweep->planPage()->folderEdit()->text().startsWith(tmp_.filePath("sessions") + "/sweep-"));
        QCOMPARE(window.findChildren<ProfileWizard*>().size(), 2);
        // A sessions folder changed in the Recording panel holds the next experiment at once,
        // beside the recordings the Sessions browser lists from it.
        window.recordingPanel()->setBaseFolder(tmp_.filePath("elsewhere"));
        menu->stepAction()->trigger();
        QList<ProfileWizard*> profiles = window.findChildren<ProfileWizard*>();
        QCOMPARE(profiles.size(), 3);
        auto newest = std::find_if(profiles.begin(), profiles.end(), [&](ProfileWizard* w) {
            return w->paramsPage()->folderEdit()->text().startsWith(tmp_.filePath("elsewhere") + "/step-");
        });
        QVERIFY(newest != profiles.end());
        // A blank sessions folder is the default one, never the working directory.
        window.recordingPanel()->setBaseFolder("  ");
        QCOMPARE(window.recordingPanel()->baseFolder(), RecordingPanel::defaultFolder());
        QVERIFY(QDir::isAbsolutePath(RecordingPanel::defaultFolder()));
        language.apply("es");
        QCOMPARE(menu->title(), QString("E&xperimentos"));
        QCOMPARE(menu->stepAction()->text(), QString("Ensayo de &escalón…"));
        language.apply("en");
    }

    // A sweep session opened from the sessions browser shows on the results page, without a rig,
    // with what its journal holds (the session of sweepWizardShowsWhatTheCoreMeasures).
    void aSessionOpenedFromTheBrowserShowsItsResults()
    {
        const QString dir = tmp_.filePath("gui_sweep");
        const std::vector<TestResult> results = readResults(dir);
        QCOMPARE(results.size(), std::size_t(12));
        QSettings settings(tmp_.filePath("finlab_open.ini"), QSettings::IniFormat);
        Language language;
        MainWindow window(simFactory(), &settings, &language);
        window.show();
        emit window.sessionsWindow()->browser()->openSweepRequested(dir);
        auto* wizard = window.findChild<SweepWizard*>();
        QVERIFY(wizard && wizard->isVisible());
        QCOMPARE(wizard->currentId(), int(SweepWizard::Results));
        SweepResultsPage* page = wizard->resultsPage();
        QCOMPARE(page->table()->rowCount(), 12);
        CsvTable csv;
        QString error;
        QVERIFY2(CsvTable::read(dir + "/results.csv", &csv, &error), qPrintable(error));
        const int fwd = csv.column("forward_N");
        for (int row = 0; row < 12; ++row)
            QCOMPARE(page->table()->item(row, fwd)->data(Qt::UserRole).toDouble(), results[row].forward_N);
        const SweepSummary core = analyseSweep(results);
        QCOMPARE(page->forwardMap()->marker().value(), QPointF(core.best.waveform.f_hz, core.best.waveform.a_deg));
        QVERIFY(page->summaryLabel()->text().contains(QString::number(core.best.forward_N, 'f', 4)));
        // A folder that is not a sweep session is refused with the reason; no wizard stays open.
        SweepWizard other(window.session(), tmp_.path());
        QVERIFY(!other.openResults(tmp_.filePath("no_such_session"), &error));
        QVERIFY2(error.contains("metadata.json"), qPrintable(error));
        // A damaged metadata.json is named with what is wrong in it (it was read as no plan).
        QVERIFY(QDir().mkpath(tmp_.filePath("damaged")));
        QFile damaged(tmp_.filePath("damaged/metadata.json"));
        QVERIFY(damaged.open(QIODevice::WriteOnly));
        damaged.write("{\"plan\": {\"a_deg\": ");
        damaged.close();
        QVERIFY(!other.openResults(tmp_.filePath("damaged"), &error));
        QVERIFY2(error.contains(damaged.fileName()) && error.contains("not a JSON object") && error.contains("offset"),
                 qPrintable(error));
    }

    // Not a check: with FINLAB_SHOTS_DIR set (under Xvfb), the documentation's screenshots of
    // each wizard on a real run, at 1600 x 1000.
    void screenshots()
    {
        const QString out = qEnvironmentVariable("FINLAB_SHOTS_DIR");
        if (out.isEmpty())
            QSKIP("set FINLAB_SHOTS_DIR to take the screenshots");
        auto shoot = [&](QWidget& w, const QString& name) {
            QCoreApplication::processEvents();
            QTest::qWait(300);
            QVERIFY(w.grab().save(out + "/" + name));
        };
        RigSession session(simFactory());
        // Twenty times real time, not virtual time: under a real display the window draws more
        // slowly than a virtual-time rig queues batches for it, and the queue grew to the
        // machine's memory within minutes.
        SimRigConfig sim = sim_;
        sim.speed = 20.0;
        QString error;
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.5), qPrintable(error));
        QVERIFY(QTest::qWaitFor([&] { return !session.isTaring(); }, 10000));
        {
            const QString dir = tmp_.filePath("shot_sweep");
            SweepWizard wizard(&session, dir);
            wizard.resize(1600, 1000);
            wizard.show();
            SweepPlanPage* plan = wizard.planPage();
            const double values[3][3] = {{20, 60, 5}, {-10, 10, 10}, {0.6, 2.4, 0.2}};
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    plan->rangeBox(r, c)->setValue(values[r][c]);
            plan->folderEdit()->setText(dir);
            shoot(wizard, "sweep_plan.png");
            wizard.next();
            wizard.previewPage()->charts()->setCurrentIndex(1);
            shoot(wizard, "sweep_preview.png");
            QSignalSpy ended(wizard.runPage(), &SweepRunPage::runEnded);
            wizard.next();
            QVERIFY(ended.wait(120000));
            wizard.next();
            shoot(wizard, "sweep_results.png");
        }
        {
            ProfileWizard wizard(ProfileWizard::Kind::Step, &session, tmp_.filePath("shot_step"));
            wizard.resize(1600, 1000);
            wizard.show();
            wizard.paramsPage()->stepBox(ProfileParamsPage::StepFrom)->setValue(20.0);
            wizard.paramsPage()->stepBox(ProfileParamsPage::StepTo)->setValue(50.0);
            wizard.paramsPage()->repeatsBox()->setValue(3);
            QSignalSpy ended(wizard.runPage(), &ProfileRunPage::runEnded);
            wizard.next();
            QVERIFY(ended.wait(60000));
            wizard.next();
            shoot(wizard, "step_result.png");
        }
        {
            ProfileWizard wizard(ProfileWizard::Kind::Modulation, &session, tmp_.filePath("shot_modulate"));
            wizard.resize(1600, 1000);
            wizard.show();
            wizard.paramsPage()->modulationKindBox()->setCurrentIndex(1);
            QMetaObject::invokeMethod(wizard.paramsPage()->modulationKindBox(), "activated", Q_ARG(int, 1));
            QSignalSpy ended(wizard.runPage(), &ProfileRunPage::runEnded);
            wizard.next();
            QVERIFY(ended.wait(120000));
            wizard.next();
            shoot(wizard, "modulated_result.png");
        }
        session.disconnectRig();
    }
};

QTEST_MAIN(TestGuiWizards)
#include "tst_gui_wizards.moc"
