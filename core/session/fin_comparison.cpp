#include "session/fin_comparison.h"

#include <QDir>

#include "experiments/sweep_session.h"
#include "rig/sim/fin_preset.h"
#include "session/session_info.h"

namespace finlab {

bool buildFinComparison(const QStringList& dirs, std::vector<FinComparisonRow>* rows, QString* error)
{
    rows->clear();
    for (const QString& dir : dirs) {
        SessionInfo info;
        if (!readSessionInfo(dir, &info, error))
            return false;
        if (info.kind != SessionKind::Sweep) {
            *error = QStringLiteral("%1: a %2 session, not a sweep").arg(dir, sessionKindName(info.kind));
            return false;
        }
        std::vector<TestResult> results;
        if (info.tests > 0 && !SweepSession::readJournal(QDir(dir).filePath("journal.jsonl"), &results, error))
            return false;
        if (results.empty()) {
            *error = QStringLiteral("%1: the sweep has no completed test").arg(dir);
            return false;
        }
        FinComparisonRow row;
        row.dir = info.dir;
        row.fin = info.fin;
        row.rig = info.rig;
        row.tests = results.size();
        row.complete = info.status == SessionStatus::Complete;
        row.best = analyseSweep(results).best;
        const FinPreset* preset = findFinPreset(info.fin);
        row.fin_label = preset ? preset->label : info.fin;
        if (preset && info.rig == QLatin1String("sim"))
            row.paper_force_N = preset->best_force_N;
        if (!FinNote::read(dir, &row.note, error))
            return false;
        rows->push_back(row);
    }
    return true;
}

}  // namespace finlab
