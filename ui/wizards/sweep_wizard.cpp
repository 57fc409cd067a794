#include "wizards/sweep_wizard.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonObject>

#include "experiments/session_metadata.h"
#include "experiments/sweep_session.h"
#include "io/json_file.h"
#include "screen_fit.h"
#include "session/rig_session.h"
#include "wizards/run_folder.h"
#include "wizards/sweep_plan_page.h"
#include "wizards/sweep_preview_page.h"
#include "wizards/sweep_results_page.h"
#include "wizards/sweep_run_page.h"

namespace finlab::ui {

SweepWizard::SweepWizard(RigSession* session, const QString& default_dir, QWidget* parent)
    : QWizard(parent), session_(session)
{
    setWindowTitle(tr("Sweep"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage);
    setOption(QWizard::NoCancelButtonOnLastPage);
    plan_page_ = new SweepPlanPage(this, default_dir);
    preview_page_ = new SweepPreviewPage(this);
    run_page_ = new SweepRunPage(this);
    results_page_ = new SweepResultsPage(this);
    setPage(Plan, plan_page_);
    setPage(Preview, preview_page_);
    setPage(Run, run_page_);
    setPage(Results, results_page_);
    resizeWithinScreen(this, {1100, 760});
}

SweepWizard::~SweepWizard() = default;

bool SweepWizard::openForResume(const QString& dir, QString* error)
{
    if (!session_->isConnected()) {
        *error = tr("Connect the rig the session was recorded on first.");
        return false;
    }
    // Held from here to the run's end: resume() writes metadata.json, and the run the journal.
    if (QString why = claimRunFolder(dir, RunFolderUse::ExistingSession, &folder_lock_); !why.isEmpty()) {
        *error = why;
        return false;
    }
    const auto refuse = [this, error](const QString& why) {
        folder_lock_.release();
        *error = why;
        return false;
    };
    // Before opening it, and under the lock (a run that held it may have completed it): resume()
    // records the resume in metadata.json, and a complete session is not to be touched.
    if (SweepSession::isComplete(dir)) {
        std::vector<TestResult> done;
        QString ignored;
        SweepSession::readJournal(QDir(dir).filePath(QStringLiteral("journal.jsonl")), &done, &ignored);
        return refuse(tr("The sweep in %1 is complete (%2 tests): nothing is left to resume.").arg(dir).arg(done.size()));
    }
    // Read without keeping it open: the run page opens it again when the run starts.
    SweepSession probe;
    QString message;
    if (!probe.resume(dir, &message))
        return refuse(message);
    QString ignored;
    probe.close(&ignored);
    const QJsonObject stored = probe.metadata().value("rig_options").toObject();
    const QJsonObject now = rigOptionsRecord(session_->spec(), session_->rigMetadata(), ForceMapping{}, session_->limits());
    for (const char* key : {"rig", "fin", "seed", "speed_limit_deg_Hz"})
        if (stored.value(key) != now.value(key)) {
            const auto text = [](const QJsonValue& v) { return v.isDouble() ? QString::number(v.toDouble()) : v.toString(); };
            return refuse(tr("%1/metadata.json: the session was started with %2 = %3, the connected rig has %4; "
                             "connect the same rig to resume it.")
                              .arg(dir, QString::fromLatin1(key), text(stored.value(key)), text(now.value(key))));
        }
    SweepPlan plan;
    if (!SweepPlan::fromJson(probe.metadata().value("plan").toObject(), session_->limits(), &plan, &message))
        return refuse(dir + "/metadata.json: plan: " + message);
    state_.plan = plan;
    state_.dir = dir;
    state_.resume = true;
    state_.tare_s = probe.metadata().value("tare_s").toDouble(2.0);
    state_.done = probe.completed();
    plan_page_->showPlan(plan, dir, state_.tare_s);
    return true;
}

bool SweepWizard::openResults(const QString& dir, QString* error)
{
    const QString metadata_path = QDir(dir).filePath(QStringLiteral("metadata.json"));
    if (!QFileInfo::exists(metadata_path)) {
        *error = tr("%1: not a sweep session (no metadata.json)").arg(dir);
        return false;
    }
    QJsonObject metadata;
    if (!loadJsonFile(metadata_path, &metadata, error))
        return false;
    SweepPlan plan;
    QString message;
    // The plan as it was run: checked against the limits it was run under, not the connected rig's.
    if (!SweepPlan::fromJson(metadata.value("plan").toObject(), RigLimits{}, &plan, &message)) {
        *error = tr("%1: plan: %2").arg(metadata_path, message);
        return false;
    }
    std::vector<TestResult> results;
    if (!SweepSession::readJournal(QDir(dir).filePath(QStringLiteral("journal.jsonl")), &results, &message))
        return (*error = message), false;
    if (results.empty()) {
        *error = tr("%1: the session has no completed test yet").arg(dir);
        return false;
    }
    state_.plan = plan;
    state_.dir = dir;
    state_.done = results;
    state_.results = results;
    state_.summary = analyseSweep(results);
    setStartId(Results);
    return true;
}

void SweepWizard::reject()
{
    // Closing during a run aborts it: the tail is centred and the tests done stay in the session.
    run_page_->abortRun();
    QWizard::reject();
}

}  // namespace finlab::ui
