#include "identification/step_records.h"

#include <QJsonArray>
#include <cmath>

#include "identification/table_columns.h"
#include "io/csv_table.h"

namespace finlab {

bool loadStepRecord(const QString& path, const StepColumns& columns, StepRecord* out, std::size_t* skipped,
                    QString* error)
{
    if (columns.output.isEmpty() || columns.output.size() > 2 || columns.output.contains(QString())) {
        *error = QStringLiteral("--output: give one column, or two (X,Y) for their magnitude");
        return false;
    }
    CsvTable table;
    UsedColumns cols;
    if (!CsvTable::read(path, &table, error)
        || !selectColumns(table, QStringList{columns.time, columns.input} + columns.output, &cols, error))
        return false;
    StepRecord r{path, cols[columns.time], cols[columns.input], cols[columns.output[0]]};
    if (columns.output.size() == 2)
        for (std::size_t i = 0; i < r.y.size(); ++i)
            r.y[i] = std::hypot(r.y[i], cols[columns.output[1]][i]);
    if (!checkIncreasing(path, columns.time, r.t, error))
        return false;
    if (r.t.size() < 10) {
        *error = QStringLiteral("%1: %2 usable rows (%3 skipped for empty cells); a step fit needs at least 10")
                     .arg(path).arg(r.t.size()).arg(cols.skipped_rows);
        return false;
    }
    *skipped = cols.skipped_rows;
    *out = std::move(r);
    return true;
}

QJsonObject fopdtFitFileJson(const FopdtFitResult& r, const QStringList& record_paths, std::size_t rows,
                             std::size_t skipped_rows)
{
    QJsonObject json = r.model.toJson();
    json["start"] = QJsonObject{{"K", r.start.K}, {"tau_s", r.start.tau_s}, {"L_s", r.start.L_s}};
    json["steps"] = double(r.steps);
    json["records"] = QJsonArray::fromStringList(record_paths);
    json["rows"] = double(rows);
    json["skipped_rows"] = double(skipped_rows);
    QJsonArray offsets;
    for (double o : r.offsets) offsets.append(o);
    json["offsets"] = offsets;
    json["residuals"] = QJsonObject{{"rmse", r.rmse}, {"lag1_autocorrelation", r.residual_lag1}};
    json["evaluations"] = r.evaluations;
    return json;
}

}  // namespace finlab
