#pragma once
// The paper's fin table from sweep sessions: for each session (one fin each), the best regime
// the core's analyseSweep finds in its journal, its mean forward force, and the operator's
// swim-ability note. On the simulated rig the paper's own value for the preset is given beside
// it, since the simulator is calibrated to that table.
#include <QString>
#include <optional>
#include <vector>

#include "experiments/sweep_result.h"
#include "session/fin_note.h"

namespace finlab {

struct FinComparisonRow {
    QString dir;
    QString fin;        // preset name as recorded
    QString fin_label;  // "Polyester 1.016 mm, large", or the name when it is no preset
    QString rig;
    std::size_t tests = 0;
    bool complete = false;
    TestResult best;    // analyseSweep(journal).best
    std::optional<double> paper_force_N;  // simulated rig with a known preset only
    FinNote note;
};

// One row per sweep session folder; false with *error naming the first folder that is not a
// sweep session or holds no completed test.
bool buildFinComparison(const QStringList& dirs, std::vector<FinComparisonRow>* rows, QString* error);

}  // namespace finlab
