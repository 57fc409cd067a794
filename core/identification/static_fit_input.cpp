#include "identification/static_fit_input.h"

#include "identification/table_columns.h"

namespace finlab {

bool prepareStaticFitInput(const CsvTable& table, const StaticFitColumns& columns, const std::vector<NamedBasket>& baskets,
                           StaticFitInput* out, QString* error)
{
    StaticFitInput in;
    in.path = table.path;
    in.columns = columns;
    auto pick = [&](const QString& given, const QString& preferred, const QString& fallback) {
        if (!given.isEmpty())
            return given;
        return table.column(preferred) < 0 && table.column(fallback) >= 0 ? fallback : preferred;
    };
    in.columns.a_column = pick(columns.a_column, "a_deg", "a");
    in.columns.b_column = pick(columns.b_column, "b_deg", "b");

    bool derivatives = false, uses_b = false;
    for (const NamedBasket& b : baskets)
        for (const RegressorTerm& t : b.terms) {
            derivatives = derivatives || t.usesDerivatives();
            for (const RegressorFactor& f : t.factors)
                uses_b = uses_b || f.signal == 1;
        }
    in.used = QStringList{columns.target, in.columns.a_column};
    if (uses_b) in.used << in.columns.b_column;
    if (derivatives) in.used << columns.time_column;
    UsedColumns cols;
    if (!selectColumns(table, in.used, &cols, error))
        return false;
    const std::size_t n = cols[columns.target].size();
    in.t.resize(n);
    for (std::size_t i = 0; i < n; ++i) in.t[i] = double(i);
    std::vector<double> b(n, 0.0);
    if (derivatives) {
        in.t = cols[columns.time_column];
        in.uses_time = true;
        if (!checkIncreasing(table.path, columns.time_column, in.t, error))
            return false;
    }
    if (uses_b)
        b = cols[in.columns.b_column];
    in.data = StaticFitData{InputSeries::fromSamples(in.t, cols[in.columns.a_column], b), cols[columns.target]};
    in.total_rows = cols.total_rows;
    in.skipped_rows = cols.skipped_rows;
    *out = std::move(in);
    return true;
}

bool loadStaticFitInput(const QString& path, const StaticFitColumns& columns, const std::vector<NamedBasket>& baskets,
                        StaticFitInput* out, QString* error)
{
    CsvTable table;
    if (!CsvTable::read(path, &table, error))
        return false;
    return prepareStaticFitInput(table, columns, baskets, out, error);
}

std::vector<NamedBasket> withoutDerivatives(const std::vector<NamedBasket>& baskets)
{
    std::vector<NamedBasket> out;
    for (const NamedBasket& b : baskets) {
        NamedBasket kept{b.name, {}};
        for (const RegressorTerm& t : b.terms)
            if (!t.usesDerivatives())
                kept.terms.push_back(t);
        if (out.empty() || kept.terms.size() > out.back().terms.size())
            out.push_back(std::move(kept));
    }
    return out;
}

bool compareBasketsOn(const StaticFitInput& in, const std::vector<NamedBasket>& baskets, int folds, BasketComparison* out,
                      QString* error)
{
    if (!compareBaskets(in.data, in.columns.target, baskets, folds, out, error))
        return false;
    for (StaticFitResult& r : out->fits) {
        r.model.a_column = in.columns.a_column;
        r.model.b_column = in.columns.b_column;
    }
    return true;
}

QJsonObject comparisonFileJson(const BasketComparison& c, const StaticFitInput& in)
{
    QJsonObject json = c.toJson();
    json["input"] = in.path;
    json["skipped_rows"] = double(in.skipped_rows);
    return json;
}

}  // namespace finlab
