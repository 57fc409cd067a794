#pragma once
// Step-test records as `finlab fit-step` (and the window's FOPDT view) read them from CSV files,
// and the JSON both write for the fitted model.
#include <QJsonObject>
#include <QStringList>
#include <vector>

#include "identification/fopdt_fit.h"

namespace finlab {

struct StepColumns {
    QString time = QStringLiteral("t_s");
    QString input;         // e.g. a_deg
    QStringList output;    // one column, or two (X, Y) fitted as the magnitude hypot(X, Y)
};

// One record from `path`: rows with an empty used cell skipped and counted in *skipped; refuses
// (false, *error naming the file) a missing column, a time that does not increase, fewer than 10
// usable rows, or an output of other than one or two columns.
bool loadStepRecord(const QString& path, const StepColumns& columns, StepRecord* out, std::size_t* skipped,
                    QString* error);

// The file `finlab fit-step --json` writes: the model ("kind": "fopdt", `FopdtModel::toJson`) and
// the two-point start, steps, records, rows, skipped rows, offsets, residual figures, evaluations.
QJsonObject fopdtFitFileJson(const FopdtFitResult& r, const QStringList& record_paths, std::size_t rows,
                             std::size_t skipped_rows);

}  // namespace finlab
