#include "identification/table_columns.h"

#include <cmath>

namespace finlab {

bool selectColumns(const CsvTable& table, const QStringList& names, UsedColumns* out, QString* error)
{
    UsedColumns u;
    for (const QString& n : names) {
        if (u.names.contains(n))
            continue;
        if (table.column(n) < 0) {
            *error = QStringLiteral("%1: no column '%2' (columns: %3)").arg(table.path, n, table.columns.join(", "));
            return false;
        }
        u.names << n;
    }
    u.values.resize(u.names.size());
    u.total_rows = table.rows();
    for (std::size_t i = 0; i < table.rows(); ++i) {
        bool empty = false;
        for (const QString& n : u.names)
            empty = empty || std::isnan(table.values(n)[i]);
        if (empty) {
            ++u.skipped_rows;
            continue;
        }
        for (int c = 0; c < u.names.size(); ++c)
            u.values[c].push_back(table.values(u.names[c])[i]);
    }
    *out = u;
    return true;
}

bool checkIncreasing(const QString& path, const QString& name, const std::vector<double>& t, QString* error)
{
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1])) {
            *error = QStringLiteral("%1: column '%2' does not increase at used row %3 (%4 after %5)")
                         .arg(path, name).arg(i + 1).arg(t[i]).arg(t[i - 1]);
            return false;
        }
    return true;
}

}  // namespace finlab
