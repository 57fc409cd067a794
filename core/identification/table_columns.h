#pragma once
// The columns a fit uses, taken from a CsvTable: rows with an empty cell (NaN) in any of them are
// skipped and counted, never filled in.
#include <QString>
#include <QStringList>
#include <vector>

#include "io/csv_table.h"

namespace finlab {

struct UsedColumns {
    QStringList names;
    std::vector<std::vector<double>> values;  // values[column][kept row]
    std::size_t total_rows = 0, skipped_rows = 0;

    const std::vector<double>& operator[](const QString& name) const { return values.at(names.indexOf(name)); }
};

// Fails with "FILE: no column 'x' (columns: ...)" when a name is missing.
bool selectColumns(const CsvTable& table, const QStringList& names, UsedColumns* out, QString* error);

// Fails with "FILE: column 't_s' does not increase at data row N" unless strictly increasing.
bool checkIncreasing(const QString& path, const QString& name, const std::vector<double>& t, QString* error);

}  // namespace finlab
