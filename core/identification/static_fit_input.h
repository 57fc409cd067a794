#pragma once
// The rows a static fit (`finlab fit`, the window's model view) works on, taken from a CSV the
// way `finlab fit` takes them: a and b from a_deg/b_deg (or a/b), the time column only when a
// basket has derivative terms, b only when a basket uses it, rows with an empty used cell
// skipped and counted. One function for both, so the window shows what the command computes.
#include <QString>
#include <QStringList>
#include <vector>

#include "identification/static_fit.h"
#include "io/csv_table.h"

namespace finlab {

struct StaticFitColumns {
    QString target;
    QString a_column;           // empty: a_deg, or a when the table has no a_deg
    QString b_column;           // empty: b_deg, or b
    QString time_column = QStringLiteral("t_s");
};

struct StaticFitInput {
    QString path;
    StaticFitColumns columns;   // with a_column and b_column resolved
    QStringList used;           // the columns read
    bool uses_time = false;     // t holds the time column; otherwise the row number from 0
    std::vector<double> t;
    StaticFitData data;
    std::size_t total_rows = 0, skipped_rows = 0;
};

// False with *error naming the file and column (missing column, time not increasing).
bool prepareStaticFitInput(const CsvTable& table, const StaticFitColumns& columns, const std::vector<NamedBasket>& baskets,
                           StaticFitInput* out, QString* error);

// Reads `path` and prepares it; *error names the file (and line) on a bad file.
bool loadStaticFitInput(const QString& path, const StaticFitColumns& columns, const std::vector<NamedBasket>& baskets,
                        StaticFitInput* out, QString* error);

// The baskets without their derivative terms, for data of held regimes (a sweep's results.csv:
// one row per test, nothing to differentiate): a basket that only adds derivatives is left out,
// the others keep their names, which still read as "the previous one plus two terms".
std::vector<NamedBasket> withoutDerivatives(const std::vector<NamedBasket>& baskets);

// compareBaskets on the input, the models labelled with the columns they were fitted on.
bool compareBasketsOn(const StaticFitInput& in, const std::vector<NamedBasket>& baskets, int folds, BasketComparison* out,
                      QString* error);

// What `finlab fit --compare --json` writes: the comparison plus the input file and skipped rows.
QJsonObject comparisonFileJson(const BasketComparison& c, const StaticFitInput& in);

}  // namespace finlab
