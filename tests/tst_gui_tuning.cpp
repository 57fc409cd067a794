// The controller tuning panel: for every rule and controller type its gains, margins, Ms and
// simulated responses are `finlab tune`'s for the same model (the real binary, parsed); a hand
// edit moves the margins and the simulated response; a run on the simulated rig in virtual time
// gives the metrics the core computes from its samples, and the tail is centred after.
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QJsonDocument>
#include <QLockFile>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "control/loop_analysis.h"
#include "control/smith_predictor.h"
#include "control/tracking_files.h"
#include "control/tuning.h"
#include "io/csv_table.h"
#include "io/json_file.h"
#include "language.h"
#include "main_window.h"
#include "plot/plot_view.h"
#include "recording_panel.h"
#include "rig/sim/sim_rig.h"
#include "session/rig_session.h"
#include "session/session_info.h"
#include "support/analysis_sessions.h"
#include "support/finlab_process.h"
#include "tuning/run_comparison.h"
#include "tuning/tuning_panel.h"

using namespace finlab;
using namespace finlab::ui;
using namespace finlab::testing;

namespace {
// The shown figure without its unit: "61.35 °" -> "61.35".
QString value(const QString& shown) { return shown.section(' ', 0, 0); }

// The simulated rig in virtual time, tared.
void connectTaredInVirtualTime(RigSession& session)
{
    SimRigConfig sim;  // virtual time
    QString error;
    QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.5), qPrintable(error));
    QTRY_VERIFY(!session.isTaring());
}

// Rows of the history from `from` on in which the tail was commanded to flap: how far a run has
// gone. Not the history's length: samples queued before the run began (the GUI thread busy
// loading the model, say) reach the history after it.
std::ptrdiff_t flappedRowsSince(const PlotHistory& history, std::size_t from)
{
    const std::vector<double>& a = history.values(history.column("a_deg"));
    return std::count_if(a.begin() + std::ptrdiff_t(from), a.end(), [](double a_deg) { return a_deg > 0.0; });
}
}  // namespace

class TestGuiTuning : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString model_path_;
    TrackingRunRecord first_run_;  // the tuned PI's run on the simulated rig, unsaved, for later cases

private slots:
    void initTestCase()
    {
        // PAPER-TARGETS item 13's model, as fit-step writes it.
        model_path_ = dir_.filePath("fopdt.json");
        QString error;
        QVERIFY(saveJsonFile(model_path_, QJsonObject{{"kind", "fopdt"}, {"K", 0.00912}, {"tau_s", 0.34}, {"L_s", 0.28}},
                             &error));
    }

    // The boxes show words; the command line's names are the items' data and tooltips, and
    // what setRule and rule() take and give.
    void theBoxesShowTitlesAndTheCommandsNames()
    {
        RigSession session(simFactory());
        TuningPanel panel(&session);
        auto* rules = panel.findChild<QComboBox*>("tuningRule");
        auto* types = panel.findChild<QComboBox*>("controllerType");
        QVERIFY(rules && types);
        QHash<QString, QString> shown;
        for (int i = 0; i < rules->count(); ++i)
            if (const QString rule = rules->itemData(i).toString(); !rule.isEmpty()) {
                shown.insert(rule, rules->itemText(i));
                QVERIFY2(rules->itemText(i) != rule, qPrintable(rule));
                const QString tip = rules->itemData(i, Qt::ToolTipRole).toString();
                QVERIFY2(tip.contains(rule) || tip.contains("--smith") || tip.contains("--gains"), qPrintable(tip));
            }
        QCOMPARE(shown.size(), tuningRuleNames().size() + 8);  // smith-imc, six presets, by hand
        QCOMPARE(shown["simc"], QString("SIMC (Skogestad)"));
        QCOMPARE(shown["zn-ultimate"], QString("Ziegler–Nichols, ultimate cycle"));
        QCOMPARE(shown["paper-p100"], QString("The paper's P, Kp 100"));
        QCOMPARE(shown["paper-ff-pi"], QString("The paper's FF-PI, Kp 9, Ki 0.05"));
        QCOMPARE(shown["manual"], QString("By hand"));
        QCOMPARE(rules->itemData(rules->findData("cc"), Qt::ToolTipRole).toString(),
                 QString("On the command line: finlab tune --rule cc"));
        QVERIFY(panel.setRule("amigo"));
        QCOMPARE(panel.rule(), QString("amigo"));
        QCOMPARE(rules->currentText(), QString("AMIGO"));
        QVERIFY(!panel.setRule("AMIGO"));  // a title is not a rule's name
        QVERIFY(!panel.setRule(""));
        panel.setControllerType("pid");
        QCOMPARE(types->currentText(), QString("PID"));
        QCOMPARE(panel.controllerType(), QString("pid"));
        QCOMPARE(RunComparison::controllerTitle("smith-ff-pi"), QString("Smith-FF-PI"));
    }

    // Without a model the simulated plots are titled and their legends named; a refused rule
    // (AMIGO has no P rule) leaves nothing of the last gains on show: figures, responses, titles.
    void aRefusedRuleLeavesNothingOfTheLastGains()
    {
        RigSession session(simFactory());
        TuningPanel panel(&session);
        auto* step = panel.findChild<PlotView*>("simulatedStep");
        QVERIFY(step);
        QCOMPARE(step->title(), QString("Simulated step"));
        QStringList names;
        for (QAbstractSeries* series : step->chart()->series())
            names << series->name();
        QVERIFY2(names.contains("reference") && names.contains("force on the model"), qPrintable(names.join(",")));

        QString error;
        QVERIFY2(panel.loadModel(model_path_, &error), qPrintable(error));
        panel.setControllerType("pi");
        QVERIFY(panel.setRule("amigo"));
        QVERIFY(step->title().startsWith("Simulated step to "));
        QVERIFY(step->drawnPointCounts().value(1) > 10);
        QVERIFY(!panel.figureText("pm").isEmpty());
        panel.setControllerType("p");
        QVERIFY2(!panel.statusText().isEmpty(), "amigo has no P rule");
        QCOMPARE(panel.figureText("pm"), QString());
        QCOMPARE(step->title(), QString("Simulated step"));
        QCOMPARE(step->drawnPointCounts().value(1), qsizetype(0));
        panel.setControllerType("pi");  // and back
        QVERIFY(step->title().startsWith("Simulated step to "));
        QVERIFY(!panel.figureText("pm").isEmpty());
    }

    void everyRuleShowsFinlabTunesFigures()
    {
        RigSession session(simFactory());
        TuningPanel panel(&session);
        QString error;
        QVERIFY2(panel.loadModel(model_path_, &error), qPrintable(error));
        const QRegularExpression margins("phase margin (\\S+) deg, gain margin (\\S+), Ms (\\S+), crossover (\\S+) rad/s");
        const QRegularExpression ultimate("ultimate gain (\\S+) deg/N, ultimate period (\\S+) s");
        const QRegularExpression step("overshoot (\\S+) %, rise (\\S+) s, settling (\\S+) s; half-sine rmse (\\S+) N");
        // Every rule and type, then smith-imc (`finlab tune --smith`) and a rule with the predictor.
        struct Case { QString rule, type; bool smith; };
        QList<Case> cases;
        for (const QString& rule : tuningRuleNames())
            for (const QString type : {"p", "pi", "pid"})
                cases.append({rule, type, false});
        for (const QString type : {"p", "pi"})
            cases.append({"smith-imc", type, true});
        cases.append({"simc", "pi", true});
        int compared = 0, refused = 0;
        for (const Case& c : cases) {
            const QString& rule = c.rule;
            const QString& type = c.type;
            const QString json = dir_.filePath(rule + type + (c.smith ? "-smith" : "") + ".json");
            QStringList args{"tune", "--model", model_path_, "--type", type, "--json", json};
            if (rule != "smith-imc")
                args << "--rule" << rule;
            if (c.smith)
                args << "--smith";
            const Run r = runFinlab(args);
            panel.setControllerType(type);
            QVERIFY(panel.setRule(rule));
            panel.setSmithPredictor(c.smith);
            QCOMPARE(panel.smithPredictor(), c.smith);
            const QString what = rule + " " + type + (c.smith ? " with the predictor" : "");
            if (r.code != 0) {
                // The command refuses it (e.g. AMIGO has no P rule): the panel says the same.
                ++refused;
                QVERIFY2(r.err.contains(panel.statusText()) && !panel.statusText().isEmpty(),
                         qPrintable(what + ": " + r.err + " / " + panel.statusText()));
                continue;
            }
            const QJsonObject o = readJson(json);
            QVERIFY2(close(panel.gains().Kp, o["Kp"].toDouble()), qPrintable(what));
            QVERIFY2(close(panel.gains().Ki, o["Ki"].toDouble()), qPrintable(what));
            QVERIFY2(close(panel.gains().Kd, o["Kd"].toDouble()), qPrintable(what));
            QVERIFY2(close(panel.filterTime(), o["Tf_s"].toDouble()), qPrintable(what));
            QVERIFY2(std::abs(panel.kpBox()->value() - o["Kp"].toDouble()) <= 0.5e-4, qPrintable(what));
            const QRegularExpressionMatch m = margins.match(r.out), u = ultimate.match(r.out), s = step.match(r.out);
            QVERIFY2(m.hasMatch() && u.hasMatch() && s.hasMatch(), qPrintable(r.out));
            const QStringList keys{"pm", "gm", "ms", "wc"};
            for (int k = 0; k < 4; ++k)
                QVERIFY2(value(panel.figureText(keys[k])) == m.captured(k + 1),
                         qPrintable(what + " " + keys[k] + ": " + panel.figureText(keys[k]) + " vs " + m.captured(k + 1)));
            QCOMPARE(value(panel.figureText("ku")), u.captured(1));
            QCOMPARE(value(panel.figureText("pu")), u.captured(2));
            const QStringList response_keys{"overshoot", "rise", "settling", "hs_rmse"};
            for (int k = 0; k < 4; ++k)
                QVERIFY2(value(panel.figureText(response_keys[k])) == s.captured(k + 1),
                         qPrintable(what + " " + response_keys[k] + ": " + panel.figureText(response_keys[k])
                                    + " vs " + s.captured(k + 1)));
            QVERIFY(close(panel.figures().phase_margin_deg, o["phase_margin_deg"].toDouble()));
            QVERIFY(close(panel.figures().Ms, o["Ms"].toDouble()));
            if (rule == "simc" && type == QLatin1String("pi"))
                qInfo("simc pi: Kp %s, Ki %s, PM %s, GM %s, Ms %s", qPrintable(QString::number(panel.gains().Kp)),
                      qPrintable(QString::number(panel.gains().Ki)), qPrintable(panel.figureText("pm")),
                      qPrintable(panel.figureText("gm")), qPrintable(panel.figureText("ms")));
            ++compared;
        }
        qInfo("%d rule/type pairs equal finlab tune's figures, %d refused by both", compared, refused);
        QVERIFY(compared >= 20);
        // smith-imc ticks the predictor; unticking it leaves its gains as gains set by hand.
        QVERIFY(panel.setRule("smith-imc"));
        QVERIFY(panel.smithPredictor());
        const PidGains imc = panel.gains();
        panel.setSmithPredictor(false);
        QCOMPARE(panel.rule(), QString("manual"));
        QCOMPARE(panel.gains().Kp, imc.Kp);
        // The paper's controllers have no predictor: choosing one unticks it.
        QVERIFY(panel.setRule("smith-imc"));
        QVERIFY(panel.setRule("paper-pi"));
        QVERIFY(!panel.smithPredictor());
    }

    void editingAGainMovesTheMarginsAndTheResponse()
    {
        RigSession session(simFactory());
        TuningPanel panel(&session);
        QString error;
        QVERIFY(panel.loadModel(model_path_, &error));
        panel.setControllerType("pi");
        QVERIFY(panel.setRule("simc"));
        const double pm = panel.figures().phase_margin_deg, ms = panel.figures().Ms;
        const double overshoot = panel.responses().step_metrics.overshoot_percent;
        const std::vector<double> before = panel.responses().step.output;
        panel.kiBox()->setValue(400.0);  // as typed: the spin box emits valueChanged
        QCOMPARE(panel.rule(), QString("manual"));
        QCOMPARE(panel.gains().Ki, 400.0);
        QVERIFY(std::abs(panel.gains().Kp - 66.5727) < 1e-4);  // the other gains stay as tuned (to the box's decimals)
        QVERIFY2(panel.figures().phase_margin_deg < pm - 5, qPrintable(panel.figureText("pm")));
        QVERIFY(panel.figures().Ms > ms);
        QVERIFY(panel.responses().step_metrics.overshoot_percent > overshoot);
        QVERIFY(panel.responses().step.output != before);
        qInfo("Ki 195.8 -> 400: PM %.2f -> %.2f deg, Ms %.3f -> %.3f, overshoot %.1f -> %.1f %%", pm,
              panel.figures().phase_margin_deg, ms, panel.figures().Ms, overshoot,
              panel.responses().step_metrics.overshoot_percent);
        // What the panel shows is the core's loop analysis of the edited gains.
        const LoopFigures f = analyseLoop(FopdtPlant{0.00912, 0.34, 0.28}, panel.gains(), panel.filterTime());
        QCOMPARE(value(panel.figureText("pm")), QString::number(f.phase_margin_deg, 'g', 4));
        QCOMPARE(value(panel.figureText("ms")), QString::number(f.Ms, 'g', 4));
        // Far too much gain: the panel says the loop is unstable.
        panel.kpBox()->setValue(400.0);
        QVERIFY(!panel.figures().stable);
        QVERIFY(panel.statusText().contains("UNSTABLE"));
    }

    void aRunOnTheSimulatedRigGivesTheCoresMetricsAndCentres()
    {
        RigSession session(simFactory());
        connectTaredInVirtualTime(session);
        if (QTest::currentTestFailed())
            return;
        QString error;
        TuningPanel panel(&session);
        const QString sessions = dir_.filePath("sessions");
        panel.comparison()->setSessionsFolder([sessions] { return sessions; });
        QVERIFY(panel.loadModel(model_path_, &error));
        panel.setControllerType("pi");
        QVERIFY(panel.setRule("amigo"));
        QSignalSpy finished(&panel, &TuningPanel::runFinished);
        const QString reference = "half-sine:min=0.15,max=0.35,period=5";
        QVERIFY2(panel.runOnRig(reference, 15.0, 0.0, 1.4, &error), qPrintable(error));
        QVERIFY(panel.isRunning());
        QVERIFY(!panel.runOnRig(reference, 15.0, 0.0, 1.4, &error));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));

        // The second run: the paper's PI against the tuned one.
        QVERIFY(panel.setRule("paper-pi"));
        QVERIFY2(panel.runOnRig(reference, 15.0, 0.0, 1.4, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 30000);
        QVERIFY(finished.at(1).at(0).toBool());

        RunComparison* c = panel.comparison();
        QCOMPARE(int(c->runs().size()), 2);
        QCOMPARE(c->table()->rowCount(), 2);
        for (int i = 0; i < 2; ++i) {
            const TrackingRunRecord& run = c->runs()[i];
            QVERIFY(run.result.completed);
            QVERIFY(run.result.rows.size() >= 1400);  // 15 s at 100 Hz
            QCOMPARE(run.config.reference.spec(), reference);
            // RMSE from the recorded samples, over every row with a cycle mean.
            double sq = 0.0;
            std::size_t n = 0;
            for (const TrackingRow& row : run.result.rows)
                if (std::isfinite(row.forward_cycle_N)) {
                    sq += (row.reference_N - row.forward_cycle_N) * (row.reference_N - row.forward_cycle_N);
                    ++n;
                }
            const double rmse = std::sqrt(sq / double(n));
            QVERIFY(close(c->table()->item(i, RunComparison::Rmse)->data(Qt::UserRole).toDouble(), rmse));
            QCOMPARE(c->table()->item(i, RunComparison::Rmse)->text(), QString::number(rmse, 'f', 4));
            qInfo("%s: RMSE %.4f N over %zu samples", qPrintable(run.name), rmse, n);
        }
        QCOMPARE(c->runs()[0].name, QString("PI AMIGO"));
        QCOMPARE(c->runs()[1].name, QString("Paper PI"));
        QCOMPARE(c->runs()[1].config.pid.gains.Kp, 80.0);
        // The tuned PI follows the reference better than the paper's.
        QVERIFY(c->runs()[0].result.metrics.rmse_N < c->runs()[1].result.metrics.rmse_N);
        // Overlay: the reference and both runs.
        c->overlayPlot()->refresh();
        QCOMPARE(c->overlayPlot()->series().size(), 3);
        for (qsizetype points : c->overlayPlot()->drawnPointCounts()) QVERIFY(points > 100);

        // Each run was saved as it ended, in a session folder of its own under the sessions
        // folder, where the Sessions browser finds it: nothing is lost when the window closes.
        QCOMPARE(c->unsavedRuns(), 0);
        QVERIFY2(c->statusText().startsWith("Paper PI saved in " + sessions + "/track-"), qPrintable(c->statusText()));
        QVERIFY(c->runs()[0].saved_dir != c->runs()[1].saved_dir);
        for (const TrackingRunRecord& run : c->runs()) {
            QVERIFY2(run.saved_dir.startsWith(sessions + "/track-"), qPrintable(run.saved_dir));
            SessionInfo info;
            QVERIFY2(readSessionInfo(run.saved_dir, &info, &error), qPrintable(error));
            QCOMPARE(info.kind, SessionKind::Tracking);
            QCOMPARE(info.status, SessionStatus::Complete);
            CsvTable t;
            QVERIFY2(CsvTable::read(run.saved_dir + "/track.csv", &t, &error), qPrintable(error));
            QCOMPARE(t.rows(), run.result.rows.size());
            QCOMPARE(t.values("forward_cycle_N")[900], run.result.rows[900].forward_cycle_N);
        }
        QVERIFY(c->table()->item(0, RunComparison::Name)->toolTip().contains(c->runs()[0].saved_dir));
        first_run_ = c->runs()[0];
        first_run_.saved_dir.clear();  // as a run comes in from the rig

        // Saved by hand, a run is a tracking session as `finlab track --out` writes one: every
        // row, the metrics the table shows, the controller, the gains and where they came from.
        QPushButton* save = c->findChild<QPushButton*>("saveRun");
        QVERIFY(save);
        c->table()->setCurrentCell(0, RunComparison::Name);
        QVERIFY(save->isEnabled());
        for (int i = 0; i < 2; ++i) {
            const QString run_dir = dir_.filePath(QString("saved/run%1").arg(i));
            QVERIFY2(c->saveRun(i, run_dir, &error), qPrintable(error));
            const TrackingRunRecord& run = c->runs()[i];
            CsvTable t;
            QVERIFY2(CsvTable::read(run_dir + "/track.csv", &t, &error), qPrintable(error));
            QCOMPARE(t.columns, trackingCsvColumns());
            QCOMPARE(t.rows(), run.result.rows.size());
            QCOMPARE(t.values("forward_cycle_N").back(), run.result.rows.back().forward_cycle_N);
            QCOMPARE(t.values("a_deg")[700], run.result.rows[700].a_deg);
            QCOMPARE(t.meta.value("controller"), QString("pi"));
            QCOMPARE(t.meta.value("reference"), reference);
            QVERIFY2(t.meta.value("gains").contains(i == 0 ? "(amigo on the FOPDT)" : "(paper)"), qPrintable(t.meta.value("gains")));
            QCOMPARE(t.meta.value("rig"), QString("sim"));
            const QJsonObject m = QJsonDocument::fromJson([&] {
                                      QFile f(run_dir + "/metrics.json");
                                      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
                                  }()).object();
            QCOMPARE(m.value("rmse_N").toDouble(), run.result.metrics.rmse_N);
            QCOMPARE(m.value("gains").toObject().value("Kp").toDouble(), run.config.pid.gains.Kp);
            QCOMPARE(m.value("completed").toBool(), true);
            QCOMPARE(m.value("duration_s").toDouble(), 15.0);
            SessionInfo info;
            QVERIFY2(readSessionInfo(run_dir, &info, &error), qPrintable(error));
            QCOMPARE(info.kind, SessionKind::Tracking);
            QCOMPARE(info.status, SessionStatus::Complete);
        }
        // A folder that cannot be made is an error that names it.
        QFile blocker(dir_.filePath("blocker"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        QVERIFY(!c->saveRun(0, dir_.filePath("blocker/run"), &error));
        QVERIFY2(error.contains("blocker/run: cannot create the folder"), qPrintable(error));
        QVERIFY(!c->saveRun(2, dir_.filePath("saved/none"), &error));
        QCOMPARE(error, QString("There is no run 3"));
        QVERIFY(!QDir(dir_.filePath("saved/none")).exists());
        // A run that cannot be saved where runs go says so, is counted as unsaved, and can be
        // saved elsewhere.
        const QString blocked = dir_.filePath("blocker");
        c->setSessionsFolder([blocked] { return blocked; });
        c->addRun(first_run_);
        QCOMPARE(c->unsavedRuns(), 1);
        QVERIFY2(c->statusText().startsWith("PI AMIGO is not saved: " + blocked + ": cannot create the folder"),
                 qPrintable(c->statusText()));
        QCOMPARE(c->table()->item(2, RunComparison::Name)->toolTip(), QString("Not saved"));
        QVERIFY2(c->saveRun(2, dir_.filePath("saved/again"), &error), qPrintable(error));
        QCOMPARE(c->unsavedRuns(), 0);
        // Save run… into a sweep's folder, or into one that another run (`finlab track --out`)
        // is writing: refused on the status line, nothing written; once free, saved.
        const QString sweep_folder = dir_.filePath("a_sweep");
        QVERIFY(QDir().mkpath(sweep_folder));
        QFile sweep_metadata(sweep_folder + "/metadata.json");
        QVERIFY(sweep_metadata.open(QIODevice::WriteOnly) && sweep_metadata.write("{}") == 2);
        sweep_metadata.close();
        c->table()->setCurrentCell(0, RunComparison::Name);
        c->saveSelectedInto(sweep_folder);
        QCOMPARE(c->statusText(), QString("%1 holds another session (metadata.json); choose another folder.")
                                      .arg(QDir::toNativeSeparators(sweep_folder)));
        QVERIFY(!QFile::exists(sweep_folder + "/track.csv") && !QFile::exists(sweep_folder + "/metrics.json"));
        const QString busy = dir_.filePath("busy_track");
        QVERIFY(QDir().mkpath(busy));
        QLockFile other(busy + ".lock");
        QVERIFY(other.tryLock(0));
        c->saveSelectedInto(busy);
        QVERIFY2(c->statusText().startsWith(QString("Folder: %1 is being written by another ").arg(QDir::toNativeSeparators(busy))),
                 qPrintable(c->statusText()));
        QVERIFY(!QFile::exists(busy + "/track.csv"));
        other.unlock();
        c->saveSelectedInto(busy);
        QCOMPARE(c->statusText(), QString("Saved %1 to %2").arg(c->runs()[0].name, QDir::toNativeSeparators(busy)));
        QVERIFY(QFile::exists(busy + "/track.csv") && QFile::exists(busy + "/metrics.json"));
        QVERIFY(other.tryLock(0));  // let go once saved
        other.unlock();

        // Centred after: the samples after the run command theta = 0.
        const std::size_t rows_at_end = session.history().rows();
        QTRY_VERIFY(session.history().rows() > rows_at_end + 50);
        QCOMPARE(session.history().values(session.history().column("theta_deg")).back(), 0.0);
        QVERIFY(!session.isFlapping());
        session.disconnectRig();
    }

    void stoppingARunKeepsItsSamplesAndCentres()
    {
        RigSession session(simFactory());
        SimRigConfig sim;
        sim.speed = 1.0;  // real time: the run would take a minute
        QString error;
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        TuningPanel panel(&session);
        const QString sessions = dir_.filePath("sessions_stopped");
        panel.comparison()->setSessionsFolder([sessions] { return sessions; });
        QVERIFY(panel.loadModel(model_path_, &error));
        panel.setControllerType("pi");
        QVERIFY(panel.setRule("simc"));
        // Beyond what the model reaches within the rig's limits (K a_max = 0.547 N): refused beforehand.
        QVERIFY(!panel.runOnRig("step:to=0.9", 60.0, 0.0, 1.4, &error));
        QVERIFY2(error.contains("beyond the rig's reach"), qPrintable(error));
        QSignalSpy finished(&panel, &TuningPanel::runFinished);
        QVERIFY2(panel.runOnRig("step:to=0.3,at=0", 60.0, 0.0, 1.4, &error), qPrintable(error));
        const std::size_t rows_at_start = session.history().rows();
        QTRY_VERIFY_WITH_TIMEOUT(flappedRowsSince(session.history(), rows_at_start) > 200, 15000);  // about two seconds
        session.stop();  // the window's STOP
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY(!panel.isRunning());
        RunComparison* c = panel.comparison();
        QCOMPARE(int(c->runs().size()), 1);
        QVERIFY(!c->runs()[0].result.completed);
        QVERIFY(c->runs()[0].result.rows.size() >= 100);  // every sample of the run so far is kept
        QVERIFY(c->table()->item(0, RunComparison::Name)->text().contains("stopped"));
        // Saved as it ended, it is an interrupted tracking session with every row it has.
        const QString run_dir = c->runs()[0].saved_dir;
        QVERIFY2(run_dir.startsWith(sessions + "/track-"), qPrintable(run_dir));
        SessionInfo info;
        QVERIFY2(readSessionInfo(run_dir, &info, &error), qPrintable(error));
        QCOMPARE(info.kind, SessionKind::Tracking);
        QCOMPARE(info.status, SessionStatus::Interrupted);
        CsvTable t;
        QVERIFY2(CsvTable::read(run_dir + "/track.csv", &t, &error), qPrintable(error));
        QCOMPARE(t.rows(), c->runs()[0].result.rows.size());
        const std::size_t rows_at_end = session.history().rows();
        QTRY_VERIFY(session.history().rows() > rows_at_end + 20);
        QCOMPARE(session.history().values(session.history().column("theta_deg")).back(), 0.0);
        session.disconnectRig();
    }

    // The run table's words follow the language: a stopped run's name and the tooltips of its
    // name (where it is saved) and controller (the command line's name), and the ticks stay.
    void theRunTableSpeaksTheLanguageChosenAfterTheRuns()
    {
        QVERIFY(!first_run_.result.rows.empty());
        Language language;
        language.apply("en");
        RunComparison c;
        TrackingRunRecord stopped = first_run_;
        stopped.result.completed = false;
        const QString sessions = dir_.filePath("language_sessions");
        c.setSessionsFolder([sessions] { return sessions; });
        c.addRun(first_run_);  // saved in `sessions`
        c.setSessionsFolder({});
        c.addRun(stopped);  // not saved
        c.table()->item(0, RunComparison::Name)->setCheckState(Qt::Unchecked);
        auto name = [&c](int row) { return c.table()->item(row, RunComparison::Name); };
        QCOMPARE(name(1)->text(), first_run_.name + " (stopped)");
        QCOMPARE(name(1)->toolTip(), QString("Not saved"));
        QCOMPARE(language.apply("es"), QString("es"));
        QCOMPARE(name(0)->text(), first_run_.name);
        QVERIFY(c.runs()[0].saved_dir.startsWith(sessions));
        QCOMPARE(name(0)->toolTip(), "Guardada en " + QDir::toNativeSeparators(c.runs()[0].saved_dir));
        QCOMPARE(name(1)->text(), first_run_.name + " (detenida)");
        QCOMPARE(name(1)->toolTip(), QString("Sin guardar"));
        QCOMPARE(c.table()->item(1, RunComparison::Controller)->toolTip(),
                 "En la línea de órdenes: finlab track --controller " + first_run_.info.controller);
        QCOMPARE(name(0)->checkState(), Qt::Unchecked);
        QCOMPARE(name(1)->checkState(), Qt::Checked);
        language.apply("en");
        QCOMPARE(name(1)->text(), first_run_.name + " (stopped)");
    }

    // smith-imc runs on the rig with the predictor (finlab track's smith-pi), and the same gains
    // unticked run without it. Each run's commands are replayed from its recorded rows through a
    // PidController fed the estimate, plus a SmithPredictor's correction for the first: they are
    // the commands the rig was sent, and without the predictor the first run's are not.
    void aSmithRunOnTheRigUsesThePredictor()
    {
        RigSession session(simFactory());
        connectTaredInVirtualTime(session);
        if (QTest::currentTestFailed())
            return;
        QString error;
        TuningPanel panel(&session);
        QVERIFY(panel.loadModel(model_path_, &error));
        panel.setControllerType("pi");
        QVERIFY(panel.setRule("smith-imc"));
        QSignalSpy finished(&panel, &TuningPanel::runFinished);
        const QString reference = "half-sine:min=0.15,max=0.35,period=5";
        QVERIFY2(panel.runOnRig(reference, 15.0, 0.0, 1.4, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        panel.setSmithPredictor(false);  // the same gains, set by hand now
        QVERIFY2(panel.runOnRig(reference, 15.0, 0.0, 1.4, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 30000);
        QVERIFY(finished.at(1).at(0).toBool());

        RunComparison* c = panel.comparison();
        QCOMPARE(int(c->runs().size()), 2);
        const TrackingRunRecord& smith = c->runs()[0];
        const TrackingRunRecord& plain = c->runs()[1];
        QCOMPARE(smith.name, QString("Smith-PI IMC"));
        QCOMPARE(smith.info.controller, QString("smith-pi"));
        QCOMPARE(smith.info.gains_source, QString("imc on the delay-free FOPDT"));
        QVERIFY(smith.config.smith.has_value());
        QCOMPARE(smith.config.smith->L_s, 0.28);
        QVERIFY(std::abs(smith.config.pid.gains.Kp - 0.34 / (0.00912 * 0.28)) < 1e-9);
        QCOMPARE(plain.info.controller, QString("pi"));
        QVERIFY(!plain.config.smith.has_value());
        QCOMPARE(plain.config.pid.gains.Kp, smith.config.pid.gains.Kp);
        QCOMPARE(c->table()->item(0, RunComparison::Controller)->text(), QString("Smith-PI"));
        QVERIFY(c->table()->item(0, RunComparison::Controller)->toolTip().endsWith("finlab track --controller smith-pi"));
        // The largest difference between the recorded commands and a replay of the run, which
        // follows TrackingRunner: every sample a control step; without an estimate the command
        // is held; the controller starts from rest at the first estimate.
        auto replayed = [](const TrackingRunRecord& run, bool with_predictor) {
            PidSettings settings = run.config.pid;
            settings.u_min = 0.0;
            settings.u_max = run.config.limits.maxAmplitude(run.config.b_deg, run.config.f_hz);
            PidController pid(settings);
            SmithPredictor predictor(run.config.smith.value_or(FopdtPlant{0.00912, 0.34, 0.28}));
            bool started = false;
            double worst = 0.0, last_t = 0.0, a = 0.0;
            for (std::size_t i = 0; i < run.result.rows.size(); ++i) {
                const TrackingRow& row = run.result.rows[i];
                const double correction = with_predictor ? predictor.advance(row.t_s) : 0.0;
                if (!std::isnan(row.estimate_N)) {
                    if (!started)
                        pid.reset();
                    started = true;
                    a = pid.update(row.reference_N, row.estimate_N + correction, i == 0 ? 0.0 : row.t_s - last_t).u;
                }
                predictor.setCommand(a);
                worst = std::max(worst, std::abs(a - row.a_deg));
                last_t = row.t_s;
            }
            return worst;
        };
        QVERIFY2(replayed(smith, true) < 1e-9, qPrintable(QString::number(replayed(smith, true))));
        QVERIFY2(replayed(smith, false) > 1.0, qPrintable(QString::number(replayed(smith, false))));
        QVERIFY2(replayed(plain, false) < 1e-9, qPrintable(QString::number(replayed(plain, false))));
        session.disconnectRig();
    }

    void withoutARigTheRunIsRefused()
    {
        RigSession session(simFactory());
        TuningPanel panel(&session);
        QString error;
        QVERIFY(panel.loadModel(model_path_, &error));
        QVERIFY(!panel.runOnRig("step:to=0.3", 5.0, 0.0, 1.4, &error));
        QVERIFY2(error.contains("Connect"), qPrintable(error));
        QVERIFY(!panel.loadModel(dir_.filePath("missing.json"), &error));
    }

    // The window saves the panel's runs in its sessions folder (the Recording panel's), and asks
    // before closing only when a run could not be saved and would be lost.
    void closingTheWindowAsksOnlyWhenARunWouldBeLost()
    {
        QVERIFY(!first_run_.result.rows.empty());
        QSettings settings(dir_.filePath("close.ini"), QSettings::IniFormat);
        Language language;
        MainWindow window(simFactory(), &settings, &language);
        window.show();
        RunComparison* c = window.tuningPanel()->comparison();
        window.recordingPanel()->setBaseFolder(dir_.filePath("window_sessions"));
        c->addRun(first_run_);
        QVERIFY2(c->runs()[0].saved_dir.startsWith(dir_.filePath("window_sessions") + "/track-"),
                 qPrintable(c->runs()[0].saved_dir));
        window.recordingPanel()->setBaseFolder(dir_.filePath("blocker"));  // a file: no folder there
        c->addRun(first_run_);
        QCOMPARE(c->unsavedRuns(), 1);

        QString asked;
        auto answer = [&asked](QMessageBox::StandardButton button) {
            auto* poll = new QTimer;
            QObject::connect(poll, &QTimer::timeout, poll, [poll, &asked, button] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (!box)
                    return;
                asked = box->text();
                box->button(button)->click();
                poll->deleteLater();
            });
            poll->start(10);
        };
        answer(QMessageBox::Cancel);
        QVERIFY(!window.close());
        QVERIFY(window.isVisible());
        QVERIFY2(asked.startsWith("Rig runs of the tuning panel that could not be saved: 1."), qPrintable(asked));

        // Saved by hand, nothing would be lost: it closes without asking, and a run still going
        // on the rig is stopped, kept and saved as a stopped run.
        QString error;
        QVERIFY2(c->saveRun(1, dir_.filePath("saved/by_hand"), &error), qPrintable(error));
        QCOMPARE(c->unsavedRuns(), 0);
        window.recordingPanel()->setBaseFolder(dir_.filePath("window_sessions"));
        SimRigConfig sim;
        sim.speed = 1.0;  // real time: the run would take a minute
        QVERIFY2(window.session()->connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        TuningPanel* panel = window.tuningPanel();
        QVERIFY(panel->loadModel(model_path_, &error));
        panel->setControllerType("pi");
        QVERIFY(panel->setRule("simc"));
        QVERIFY2(panel->runOnRig("step:to=0.3,at=0", 60.0, 0.0, 1.4, &error), qPrintable(error));
        const std::size_t rows_at_start = window.session()->history().rows();
        QTRY_VERIFY_WITH_TIMEOUT(flappedRowsSince(window.session()->history(), rows_at_start) > 150, 15000);
        asked.clear();
        QVERIFY(window.close());
        QVERIFY(asked.isEmpty());
        QVERIFY(!window.isVisible());
        QVERIFY(!window.session()->isConnected());
        QCOMPARE(int(c->runs().size()), 3);
        const TrackingRunRecord& stopped = c->runs()[2];
        QVERIFY(!stopped.result.completed);
        QVERIFY(stopped.result.rows.size() >= 100);
        QVERIFY2(stopped.saved_dir.startsWith(dir_.filePath("window_sessions") + "/track-"), qPrintable(stopped.saved_dir));
        SessionInfo info;
        QVERIFY2(readSessionInfo(stopped.saved_dir, &info, &error), qPrintable(error));
        QCOMPARE(info.status, SessionStatus::Interrupted);
    }
};

QTEST_MAIN(TestGuiTuning)
#include "tst_gui_tuning.moc"
