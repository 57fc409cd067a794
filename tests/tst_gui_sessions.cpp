// The sessions browser, the fin comparison and the PDF report on sessions made here: a recording
// through RigSession on the simulated rig, sweeps of two fins and a step test with the real
// `finlab` binary, and a sweep cut off partway (its journal as a killed run leaves it).
#include "support/finlab_process.h"
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "experiments/sweep_session.h"
#include "io/csv_table.h"
#include "language.h"
#include "main_window.h"
#include "wizards/sweep_wizard.h"
#include "plot/data_chart_view.h"
#include "rig/sim/fin_preset.h"
#include "session/fin_note.h"
#include "session/rig_session.h"
#include "sessions/fin_comparison_view.h"
#include "sessions/sessions_browser.h"
#include "sessions/sessions_window.h"

using namespace finlab;
using namespace finlab::ui;
using namespace finlab::testing;

namespace {
RigFactory simOnly()
{
    return [](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
        return std::make_unique<SimRig>(sim);
    };
}

const char* kPlan = R"({"name": "fins", "a_deg": {"from": 40, "to": 60, "step": 10},
    "b_deg": {"from": 0, "to": 0, "step": 5}, "f_Hz": {"from": 1.0, "to": 1.4, "step": 0.2}})";

int pdfPages(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    const QByteArray pdf = f.readAll();
    if (!pdf.startsWith("%PDF"))
        return -1;
    // Page objects, not the /Pages tree node.
    return int(QString::fromLatin1(pdf).count(QRegularExpression("/Type\\s*/Page(?![s\\w])")));
}

struct SummaryForTest {
    TestResult best;
    std::size_t tests = 0;
};

SummaryForTest summaryOf(const QString& dir)
{
    std::vector<TestResult> results;
    QString error;
    if (!SweepSession::readJournal(dir + "/journal.jsonl", &results, &error))
        qFatal("%s", qPrintable(error));
    return {analyseSweep(results).best, results.size()};
}
}  // namespace

class TestGuiSessions : public QObject {
    Q_OBJECT
private:
    QTemporaryDir tmp_;
    QString root_;
    QString recording_;
    quint64 recorded_rows_ = 0;
    QString sweep_default_, sweep_acrylic_, sweep_cut_, step_;

    QString sessionDir(const QString& name) const { return QDir(root_).filePath(name); }

    const SessionInfo* find(const SessionsBrowser& b, const QString& dir)
    {
        for (const SessionInfo& s : b.sessions())
            if (s.dir == QDir(dir).absolutePath())
                return &s;
        return nullptr;
    }

private slots:
    void initTestCase()
    {
        root_ = tmp_.filePath("sessions");
        QVERIFY(QDir().mkpath(root_));

        // A recording as the window makes it: RigSession on the simulated rig, in virtual time.
        RigSession session(simOnly());
        QString error;
        QVERIFY2(session.connectRig(RigSpec{}, SimRigConfig{}, &error, 0.5), qPrintable(error));
        QTRY_VERIFY(!session.isTaring());
        QVERIFY2(session.setWaveform({60.0, 0.0, 1.4}, &error), qPrintable(error));
        QVERIFY2(session.startRecording(root_, "first draft", {{"a_deg", 60.0}}, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(session.recordedRows() >= 400, 20000);
        QVERIFY2(session.stopRecording("tank A, 60 deg, calm water", &error), qPrintable(error));
        recording_ = session.recordingFolder();
        session.disconnectRig();
        CsvTable csv;
        QVERIFY2(CsvTable::read(recording_ + "/samples.csv", &csv, &error), qPrintable(error));
        recorded_rows_ = csv.rows();
        const auto& t = csv.values("t_s");
        for (std::size_t i = 1; i < t.size(); ++i)
            QVERIFY2(t[i] > t[i - 1], qPrintable(QString("row %1: t %2 after %3").arg(i).arg(t[i]).arg(t[i - 1])));

        // Sweeps of two fins and a step test with the real binary.
        QFile plan(tmp_.filePath("fins.json"));
        QVERIFY(plan.open(QIODevice::WriteOnly));
        plan.write(kPlan);
        plan.close();
        sweep_default_ = sessionDir("sweep-1016");
        sweep_acrylic_ = sessionDir("sweep-acrylic");
        Run r = runFinlab({"sweep", "--plan", plan.fileName(), "--out", sweep_default_, "--no-samples"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = runFinlab({"sweep", "--plan", plan.fileName(), "--out", sweep_acrylic_, "--fin",
                       "acrylic-6.35-small"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        step_ = sessionDir("step-a");
        r = runFinlab({"step", "--kind", "amplitude", "--from", "0", "--to", "40", "--pre", "2", "--post", "3", "--out", step_,
                       "--tare", "0.5"});
        QVERIFY2(r.code == 0, qPrintable(r.err));

        // A sweep killed during its fifth test: four whole journal lines, a torn fifth, no summary.
        sweep_cut_ = sessionDir("sweep-cut");
        QVERIFY(QDir().mkpath(sweep_cut_));
        QVERIFY(QFile::copy(sweep_default_ + "/metadata.json", sweep_cut_ + "/metadata.json"));
        QFile whole(sweep_default_ + "/journal.jsonl");
        QVERIFY(whole.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = whole.readAll().split('\n');
        QFile cut(sweep_cut_ + "/journal.jsonl");
        QVERIFY(cut.open(QIODevice::WriteOnly));
        for (int i = 0; i < 4; ++i)
            cut.write(lines[i] + '\n');
        cut.write(lines[4].left(lines[4].size() / 2));
        cut.close();
    }

    void listsEverySessionWithItsKindStatusAndMetadata()
    {
        SessionsBrowser b;
        b.setFolders({root_, tmp_.filePath("does-not-exist")});
        QCOMPARE(int(b.sessions().size()), 5);
        auto* table = b.findChild<QTableWidget*>("sessionsTable");
        QCOMPARE(table->rowCount(), 5);

        const SessionInfo* rec = find(b, recording_);
        QVERIFY(rec);
        QCOMPARE(rec->kind, SessionKind::Recording);
        QCOMPARE(rec->status, SessionStatus::Complete);
        QCOMPARE(rec->rig, QString("sim"));
        QCOMPARE(rec->fin, QString("polyester-1.016-large"));
        QCOMPARE(rec->notes, QString("tank A, 60 deg, calm water"));
        QVERIFY2(std::abs(rec->duration_s - (recorded_rows_ - 1) / 100.0) < 1e-6, qPrintable(QString::number(rec->duration_s)));

        const SessionInfo* full = find(b, sweep_default_);
        QVERIFY(full);
        QCOMPARE(full->kind, SessionKind::Sweep);
        QCOMPARE(full->status, SessionStatus::Complete);
        QCOMPARE(full->tests, qint64(9));
        QCOMPARE(full->planned_tests, qint64(9));
        const SessionInfo* acrylic = find(b, sweep_acrylic_);
        QVERIFY(acrylic);
        QCOMPARE(acrylic->fin, QString("acrylic-6.35-small"));
        const SessionInfo* cut = find(b, sweep_cut_);
        QVERIFY(cut);
        QCOMPARE(cut->status, SessionStatus::Interrupted);
        QCOMPARE(cut->tests, qint64(4));
        const SessionInfo* step = find(b, step_);
        QVERIFY(step);
        QCOMPARE(step->kind, SessionKind::Step);
        QCOMPARE(step->status, SessionStatus::Complete);
        QVERIFY2(std::abs(step->duration_s - 5.0) < 0.05, qPrintable(QString::number(step->duration_s)));

        // What the operator reads in the rows.
        QVERIFY(b.selectSession(sweep_cut_));
        const int row = table->currentRow();
        QCOMPARE(table->item(row, 1)->text(), QString("sweep"));
        QCOMPARE(table->item(row, 4)->text(), QString("4 of 9 tests"));
        QCOMPARE(table->item(row, 5)->text(), QString("interrupted"));
        QVERIFY(b.selectSession(recording_));
        QCOMPARE(table->item(table->currentRow(), 2)->text(), QString("Polyester 1.016 mm, large"));
        QCOMPARE(table->item(table->currentRow(), 6)->text(), QString("tank A, 60 deg, calm water"));
        // Nothing connected to the model view here: no Models button.
        QVERIFY(!b.findChild<QPushButton*>("openModelsButton")->isVisibleTo(&b));
        // Tracking runs have nothing for the sample plots; the step test has.
        QVERIFY(b.findChild<QPushButton*>("openSessionButton")->isEnabled());
    }

    void signalsForTheOtherViewsWhenConnected()
    {
        SessionsBrowser b;
        b.setFolders({root_});
        QSignalSpy sweeps(&b, &SessionsBrowser::openSweepRequested);
        QSignalSpy replays(&b, &SessionsBrowser::openRecordingRequested);
        QSignalSpy models(&b, &SessionsBrowser::openModelsRequested);
        QVERIFY(b.selectSession(sweep_acrylic_));
        QVERIFY(b.openCurrent());
        QCOMPARE(sweeps.count(), 1);
        QCOMPARE(sweeps.at(0).at(0).toString(), QDir(sweep_acrylic_).absolutePath());
        QCOMPARE(replays.count(), 0);
        QVERIFY(b.selectSession(step_));
        auto* models_button = b.findChild<QPushButton*>("openModelsButton");
        QVERIFY(models_button->isVisibleTo(&b) && models_button->isEnabled());
        models_button->click();
        QCOMPARE(models.count(), 1);
        QCOMPARE(models.at(0).at(0).toString(), QDir(step_).absolutePath());
    }

    void openingARecordingLoadsItIntoTheMainPlots()
    {
        QSettings settings(tmp_.filePath("finlab.ini"), QSettings::IniFormat);
        settings.setValue("language", "en");
        settings.setValue("record/folder", root_);
        Language language;
        MainWindow w(simOnly(), &settings, &language);
        w.show();
        w.showSessions();
        QVERIFY(QTest::qWaitForWindowExposed(w.sessionsWindow()));
        SessionsBrowser* b = w.sessionsWindow()->browser();
        QCOMPARE(int(b->sessions().size()), 5);
        QVERIFY(b->selectSession(recording_));
        auto* table = b->findChild<QTableWidget*>("sessionsTable");
        // As an operator double-clicks: a press and release, then the second press.
        const QPoint cell = table->visualItemRect(table->item(table->currentRow(), 0)).center();
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell);
        QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell);
        QVERIFY2(w.session()->replayPath() == recording_ + "/samples.csv", qPrintable(w.statusBar()->currentMessage()));
        QCOMPARE(quint64(w.session()->history().rows()), recorded_rows_);
        // A sweep opens on the sweep wizard's results page, with or without its samples.
        for (const QString& dir : {sweep_acrylic_, sweep_default_}) {
            QVERIFY(b->selectSession(dir));
            QVERIFY(b->findChild<QPushButton*>("openSessionButton")->isEnabled());
            QVERIFY(b->openCurrent());
            const auto wizards = w.findChildren<SweepWizard*>();
            QVERIFY(!wizards.isEmpty());
            SweepWizard* wizard = wizards.back();
            QCOMPARE(wizard->currentId(), int(SweepWizard::Results));
            QCOMPARE(wizard->state().dir, dir);
            QVERIFY(wizard->state().results.size() > 0);
            wizard->close();
        }
    }

    // What the browser reports (a report written, notes saved) is said in the Sessions window
    // itself, where the operator pressed the button.
    void theSessionsWindowSaysWhatTheBrowserDid()
    {
        QSettings settings(tmp_.filePath("status.ini"), QSettings::IniFormat);
        SessionsWindow win(&settings);
        win.showFor(root_);
        QVERIFY(win.statusBar()->isVisible());
        emit win.browser()->message(QStringLiteral("Report written to /tmp/r.pdf (pages: 3)"));
        QCOMPARE(win.statusBar()->currentMessage(), QString("Report written to /tmp/r.pdf (pages: 3)"));
    }

    void finComparisonShowsWhatAnalyseSweepGives()
    {
        QSettings settings(tmp_.filePath("fins.ini"), QSettings::IniFormat);
        SessionsWindow win(&settings);
        win.showFor(root_);
        SessionsBrowser* b = win.browser();
        auto* table = b->findChild<QTableWidget*>("sessionsTable");
        table->clearSelection();
        for (const QString& dir : {sweep_default_, sweep_acrylic_, recording_}) {
            for (int row = 0; row < table->rowCount(); ++row)
                if (b->sessions()[std::size_t(row)].dir == QDir(dir).absolutePath())
                    table->selectionModel()->select(table->model()->index(row, 0),
                                                    QItemSelectionModel::Select | QItemSelectionModel::Rows);
        }
        QCOMPARE(int(b->selectedSessions().size()), 3);
        b->findChild<QPushButton*>("compareFinsButton")->click();  // the recording is left out

        FinComparisonView* fins = win.finComparison();
        QCOMPARE(int(fins->rows().size()), 2);
        QTableWidget* t = fins->table();
        QCOMPARE(t->rowCount(), 2);
        const ChartData& chart = fins->chart()->data();
        QCOMPARE(chart.kind, ChartData::Kind::Bars);
        QCOMPARE(int(chart.series.size()), 2);  // measured, and the paper's value on the sim
        for (int row = 0; row < 2; ++row) {
            const FinComparisonRow& r = fins->rows()[std::size_t(row)];
            const SummaryForTest core = summaryOf(r.dir);
            const FinPreset* preset = findFinPreset(r.fin);
            QVERIFY(preset);
            QCOMPARE(r.best.forward_N, core.best.forward_N);
            QCOMPARE(t->item(row, 0)->text(), preset->label);
            QCOMPARE(t->item(row, 3)->text(), QString::number(core.best.waveform.a_deg, 'f', 1));
            QCOMPARE(t->item(row, 4)->text(), QString::number(core.best.waveform.b_deg, 'f', 1));
            QCOMPARE(t->item(row, 5)->text(), QString::number(core.best.waveform.f_hz, 'f', 2));
            QCOMPARE(t->item(row, 6)->text(), QString::number(core.best.forward_N, 'f', 4));
            QCOMPARE(t->item(row, 7)->text(), QString::number(preset->best_force_N, 'f', 4));
            QCOMPARE(chart.categories.at(row), QString(preset->label).remove("Polyester ").remove(" mm").remove(','));
            QCOMPARE(chart.series[0].y[std::size_t(row)], core.best.forward_N);
            QCOMPARE(chart.series[1].y[std::size_t(row)], preset->best_force_N);
            // The simulator is calibrated to the paper's table at the best regime (within
            // tst_sim_targets' tolerance).
            QCOMPARE(core.best.waveform.a_deg, 60.0);
            QCOMPARE(core.best.waveform.f_hz, 1.4);
            QVERIFY2(std::abs(core.best.forward_N - preset->best_force_N) < 0.015 + 0.03 * preset->best_force_N,
                     qPrintable(QString("%1: %2 N").arg(r.fin).arg(core.best.forward_N)));
        }
        // The operator's note goes into the session folder and comes back.
        const int acrylic = fins->rows()[0].fin == "acrylic-6.35-small" ? 0 : 1;
        qobject_cast<QComboBox*>(t->cellWidget(acrylic, 8))->setCurrentIndex(1);
        t->item(acrylic, 9)->setText("swims straight, slow");
        FinNote stored;
        QString error;
        QVERIFY(FinNote::read(sweep_acrylic_, &stored, &error));
        QCOMPARE(stored.swims, std::optional<bool>(true));
        QCOMPARE(stored.note, QString("swims straight, slow"));
        QVERIFY(fins->setSessions({sweep_acrylic_}, &error));
        QCOMPARE(fins->table()->item(0, 9)->text(), QString("swims straight, slow"));
        QCOMPARE(qobject_cast<QComboBox*>(fins->table()->cellWidget(0, 8))->currentText(), QString("yes"));
        // A folder that is not a sweep is refused with its name.
        QVERIFY(!fins->setSessions({recording_}, &error));
        QVERIFY2(error.contains(recording_) && error.contains("not a sweep"), qPrintable(error));
    }

    void reportsArePdfsWithTheirPages()
    {
        SessionsBrowser b;
        b.setFolders({root_});
        for (const QString& dir : {recording_, sweep_default_, sweep_cut_, step_}) {
            QVERIFY(b.selectSession(dir));
            const QString pdf = tmp_.filePath(QDir(dir).dirName() + ".pdf");
            int pages = 0;
            QString error;
            QVERIFY2(b.writeReport(pdf, &pages, &error), qPrintable(error));
            QVERIFY2(pages >= 2, qPrintable(QString("%1: %2 pages").arg(dir).arg(pages)));
            QCOMPARE(pdfPages(pdf), pages);
        }
    }

    void reportCommand()
    {
        const QString pdf = tmp_.filePath("cli.pdf");
        Run r = runFinlab({"report", "--in", sweep_acrylic_, "--out", pdf});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        const QRegularExpressionMatch m = QRegularExpression("\\((\\d+) pages?\\)").match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QCOMPARE(pdfPages(pdf), m.captured(1).toInt());

        r = runFinlab({"report", "--in", root_, "--out", pdf});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(root_) && r.err.contains("not a FinLab session"), qPrintable(r.err));
        QCOMPARE(r.err.count('\n'), 1);
        r = runFinlab({"report", "--in", sweep_acrylic_, "--out", tmp_.filePath("cli.png")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--out"));
        r = runFinlab({"report", "--out", pdf});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--in"));
    }
};

QTEST_MAIN(TestGuiSessions)
#include "tst_gui_sessions.moc"
