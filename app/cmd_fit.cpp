// finlab fit: least-squares static model of one column on regressor terms of a and b, or the
// paper's basket comparison (--compare).
#include <QFileInfo>
#include <QJsonArray>

#include "command_line.h"
#include "commands.h"
#include "identification/static_fit.h"
#include "identification/static_fit_input.h"
#include "io/json_file.h"

namespace finlab::cli {

namespace {

QString num(double v, int precision = 4) { return std::isfinite(v) ? QString::number(v, 'g', precision) : "inf"; }

void printFit(const StaticFitResult& r)
{
    const StaticModel& m = r.model;
    out() << QStringLiteral("  %1 %2 %3").arg("term", -12).arg("coefficient", 14).arg("std error", 12) << Qt::endl;
    out() << QStringLiteral("  %1 %2 %3").arg("1", -12).arg(num(m.intercept, 6), 14).arg(num(r.intercept_se, 3), 12)
          << Qt::endl;
    for (std::size_t j = 0; j < m.terms.size(); ++j) {
        const bool dep = m.dependent_terms.contains(m.terms[j].name);
        out() << QStringLiteral("  %1 %2 %3")
                     .arg(m.terms[j].name, -12)
                     .arg(dep ? QStringLiteral("dependent") : num(m.coefficients[j], 6), 14)
                     .arg(dep ? QString() : num(r.std_errors[j], 3), 12)
              << Qt::endl;
    }
    out() << "MAE " << num(r.mae_percent) << " % of the target's range (" << num(r.target_range) << "), RMSE "
          << num(r.rmse) << ", R2 " << QString::number(r.r2, 'f', 4) << ", AIC " << QString::number(r.aic, 'f', 1)
          << ", BIC " << QString::number(r.bic, 'f', 1) << Qt::endl;
    out() << "cross-validated MAE " << num(r.cv_mae_percent) << " +- " << num(r.cv_mae_se, 2) << " % (" << r.cv_folds
          << " contiguous folds)" << Qt::endl;
    out() << "rank " << r.rank << " of " << r.columns << "; cond(X) " << num(r.cond_x, 3) << " raw, "
          << num(r.cond_x_scaled, 3) << " centred and scaled; cond(XtX) " << num(r.cond_xtx, 3) << " raw, "
          << num(r.cond_xtx_scaled, 3) << " centred and scaled" << Qt::endl;
    if (r.rankDeficient())
        out() << "rank-deficient basket: " << m.dependent_terms.join(", ")
              << " cannot be told apart from the other terms on this data (coefficient null in the JSON, "
                 "the rest fitted without it)"
              << Qt::endl;
}

void printTable(const BasketComparison& c)
{
    out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9")
                 .arg("basket", -16).arg("rank", 6).arg("MAE %", 8).arg("CV MAE %", 9).arg("+-", 6).arg("R2", 7)
                 .arg("AIC", 10).arg("cond(XtX)", 10).arg("scaled", 9)
          << Qt::endl;
    for (std::size_t i = 0; i < c.fits.size(); ++i) {
        const StaticFitResult& r = c.fits[i];
        out() << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9")
                     .arg(c.baskets[i].name, -16)
                     .arg(QStringLiteral("%1/%2").arg(r.rank).arg(r.columns), 6)
                     .arg(QString::number(r.mae_percent, 'f', 2), 8)
                     .arg(QString::number(r.cv_mae_percent, 'f', 2), 9)
                     .arg(QString::number(r.cv_mae_se, 'f', 2), 6)
                     .arg(QString::number(r.r2, 'f', 4), 7)
                     .arg(QString::number(r.aic, 'f', 0), 10)
                     .arg(num(r.cond_xtx, 2), 10)
                     .arg(num(r.cond_xtx_scaled, 2), 9)
              << Qt::endl;
    }
    out() << "MAE in percent of the target's range; CV: " << c.fits.front().cv_folds << " contiguous folds" << Qt::endl;
    out() << "lowest cross-validated MAE: " << c.baskets[c.lowest_cv].name << "; recommended: "
          << c.baskets[c.recommended].name << " (the smallest basket within one standard error of the lowest)" << Qt::endl;
}

}  // namespace

int runFit(const QStringList& args)
{
    const QString cmd = "fit";
    QCommandLineParser p;
    p.addOption({"in", "Input CSV (a samples CSV, or any CSV with named columns).", "FILE.csv"});
    p.addOption({"target", "The column to model, e.g. forward_cycle_N or lateral_cycle_N.", "COLUMN"});
    p.addOption({"basket", "Regressor terms besides the intercept, e.g. a,b,a2,b2,da,ddb,a*b (default a,b).", "TERMS"});
    p.addOption({"compare", "Fit the paper's baskets {a,b}, +{da,db}, +{dda,ddb}, +{a2,b2}, +{a3,b3}, +{a4,b4}, print "
                            "the table and recommend one by cross-validated MAE."});
    p.addOption({"a-column", "Column of a (default a_deg, or a).", "COLUMN"});
    p.addOption({"b-column", "Column of b (default b_deg, or b).", "COLUMN"});
    p.addOption({"time", "Time column in s, for the derivative terms (default t_s).", "COLUMN", "t_s"});
    p.addOption({"folds", "Contiguous cross-validation folds (default 5).", "K"});
    p.addOption({"json", "Output JSON file.", "OUT.json"});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Fit a static least-squares model target = 1 + terms of a, b and their time derivatives.\n"
                     "MAE is reported in percent of the target's range.",
                     &code))
        return code;
    if (!p.isSet("in"))
        return fail(cmd, "--in: give the input CSV", kBadInput);
    if (!p.isSet("target"))
        return fail(cmd, "--target: give the column to model", kBadInput);
    if (!p.isSet("json"))
        return fail(cmd, "--json: give the output JSON file", kBadInput);
    if (p.isSet("compare") && p.isSet("basket"))
        return fail(cmd, "--compare fits the paper's baskets: leave out --basket", kBadInput);
    QString message;
    qint64 folds = 5;
    if (!integerOption(p, "folds", &folds, &message))
        return fail(cmd, message, kBadInput);
    if (folds < 2 || folds > 100)
        return fail(cmd, "--folds: give 2 to 100 folds", kBadInput);

    std::vector<NamedBasket> baskets;
    if (p.isSet("compare")) {
        baskets = paperBaskets();
    } else {
        NamedBasket b;
        b.name = p.value("basket").isEmpty() ? "a,b" : p.value("basket");
        if (!parseBasket(b.name, &b.terms, &message))
            return fail(cmd, "--basket: " + message, kBadInput);
        baskets.push_back(b);
    }
    const QString path = p.value("in");
    if (!QFileInfo::exists(path))
        return fail(cmd, path + ": no such file", kBadInput);
    if (const QString clash = sameFileClash({{"--in", path}, {"--json", p.value("json")}}); !clash.isEmpty())
        return fail(cmd, clash, kBadInput);
    StaticFitColumns columns;
    columns.target = p.value("target");
    columns.a_column = p.value("a-column");
    columns.b_column = p.value("b-column");
    columns.time_column = p.value("time");
    StaticFitInput input;
    if (!loadStaticFitInput(path, columns, baskets, &input, &message))
        return fail(cmd, message, kBadInput);
    const QString target = columns.target;
    const std::size_t n = input.data.y.size();

    out() << "fit " << target << " on " << n << " rows of " << path;
    if (input.skipped_rows > 0)
        out() << " (" << input.skipped_rows << " of " << input.total_rows << " skipped: an empty cell in "
              << input.used.join(", ") << ")";
    out() << Qt::endl;

    QJsonObject json;
    if (p.isSet("compare")) {
        BasketComparison c;
        if (!compareBasketsOn(input, baskets, int(folds), &c, &message))
            return fail(cmd, path + ": " + message, kBadInput);
        printTable(c);
        json = comparisonFileJson(c, input);
    } else {
        StaticFitOptions o;
        o.target = target;
        o.terms = baskets.front().terms;
        o.cv_folds = int(folds);
        StaticFitResult r;
        if (!fitStaticModel(input.data, o, &r, &message))
            return fail(cmd, path + ": " + message, kBadInput);
        r.model.a_column = input.columns.a_column;
        r.model.b_column = input.columns.b_column;
        out() << target << " = 1 + " << termNames(o.terms).join(" + ") << Qt::endl;
        printFit(r);
        json = r.toJson();
        json["input"] = path;
        json["skipped_rows"] = double(input.skipped_rows);
    }
    if (!saveJsonFile(p.value("json"), json, &message))
        return fail(cmd, message, kRuntimeFailure);
    out() << "wrote " << p.value("json") << Qt::endl;
    return kOk;
}

}  // namespace finlab::cli
