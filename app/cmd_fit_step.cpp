// finlab fit-step: FOPDT model K e^(-L s) / (tau s + 1) fitted to one or more step tests.
#include <QFileInfo>
#include <QJsonArray>
#include <cmath>

#include "command_line.h"
#include "commands.h"
#include "identification/fopdt_fit.h"
#include "identification/step_records.h"
#include "io/csv_writer.h"
#include "io/json_file.h"

namespace finlab::cli {

namespace {

QString pm(double v, double se)
{
    return QString::number(v, 'g', 4) + " +- " + (std::isfinite(se) ? QString::number(se, 'g', 2) : QString("?"));
}

bool writeResiduals(const QString& path, const std::vector<StepRecord>& records, const FopdtFitResult& r,
                    QString* error)
{
    CsvWriter csv;
    if (!csv.open(path, error))
        return false;
    csv.writeMeta("model", QStringLiteral("FOPDT K %1, tau %2 s, L %3 s").arg(r.model.K).arg(r.model.tau_s).arg(r.model.L_s));
    csv.writeHeader({"record", "t_s", "input", "output", "fitted", "residual"});
    for (std::size_t k = 0; k < records.size(); ++k)
        for (std::size_t i = 0; i < records[k].t.size(); ++i)
            csv.writeRow({double(k), records[k].t[i], records[k].u[i], records[k].y[i], r.fitted[k][i], r.residuals[k][i]});
    return csv.close(error);
}

}  // namespace

int runFitStep(const QStringList& args)
{
    const QString cmd = "fit-step";
    QCommandLineParser p;
    p.addOption({"in", "Step-test CSV; repeat --in to fit repeats of the same step jointly.", "FILE.csv"});
    p.addOption({"input", "The stepped input column, e.g. a_deg.", "COLUMN"});
    p.addOption({"output", "The response column, e.g. forward_cycle_N; or two columns X,Y for the magnitude "
                           "hypot(X, Y), e.g. forward_cycle_N,lateral_cycle_N (the paper's force magnitude).",
                 "COLUMN[,COLUMN]"});
    p.addOption({"time", "Time column in s (default t_s).", "COLUMN", "t_s"});
    p.addOption({"json", "Output JSON file (\"kind\": \"fopdt\").", "OUT.json"});
    p.addOption({"residuals", "Also write t, input, output, fitted and residual to this CSV.", "FILE.csv"});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Fit K exp(-L s) / (tau s + 1) to step tests: the steps are found in the input column; a "
                     "two-point start, then Levenberg-Marquardt with the delay continuous.",
                     &code, {"in"}))
        return code;
    for (const char* o : {"in", "input", "output", "json"})
        if (!p.isSet(o))
            return fail(cmd, QStringLiteral("--%1: required (see finlab fit-step --help)").arg(o), kBadInput);

    const QString in_col = p.value("input"), out_col = p.value("output"), t_col = p.value("time");
    const QStringList out_parts = out_col.split(QLatin1Char(','));
    if (out_parts.size() > 2 || out_parts.contains(QString()))
        return fail(cmd, "--output: give one column, or two (X,Y) for their magnitude", kBadInput);
    std::vector<StepRecord> records;
    std::size_t rows = 0, skipped = 0;
    QString message;
    StepColumns columns{t_col, in_col, out_parts};
    QList<std::pair<QString, QString>> files{{"--json", p.value("json")}, {"--residuals", p.value("residuals")}};
    for (const QString& path : p.values("in"))
        files.prepend({"--in", path});
    if (const QString clash = sameFileClash(files); !clash.isEmpty())
        return fail(cmd, clash, kBadInput);
    for (const QString& path : p.values("in")) {
        if (!QFileInfo::exists(path))
            return fail(cmd, path + ": no such file", kBadInput);
        StepRecord r;
        std::size_t record_skipped = 0;
        if (!loadStepRecord(path, columns, &r, &record_skipped, &message))
            return fail(cmd, message, kBadInput);
        rows += r.t.size();
        skipped += record_skipped;
        records.push_back(r);
    }

    FopdtFitResult r;
    if (!fitFopdt(records, {}, &r, &message))
        return fail(cmd, message, kBadInput);
    r.model.input = in_col;
    r.model.output = out_col;
    const FopdtModel& m = r.model;
    out() << "fit-step: " << r.steps << (r.steps == 1 ? " step" : " steps") << " in " << records.size()
          << (records.size() == 1 ? " record, " : " records, ") << rows << " rows";
    if (skipped > 0)
        out() << " (" << skipped << " skipped: an empty cell in " << t_col << ", " << in_col << " or " << out_col << ")";
    out() << Qt::endl;
    out() << "two-point start: K " << QString::number(r.start.K, 'g', 4) << ", tau " << QString::number(r.start.tau_s, 'g', 3)
          << " s, L " << QString::number(r.start.L_s, 'g', 3) << " s" << Qt::endl;
    out() << "FOPDT " << (out_parts.size() == 2 ? "|" + out_col + "|" : out_col) << " / " << in_col << ": K " << pm(m.K, m.K_se) << ", tau " << pm(m.tau_s, m.tau_se)
          << " s, L " << pm(m.L_s, m.L_se) << " s; fit " << QString::number(m.fit_percent, 'f', 1) << " %" << Qt::endl;
    if (!std::isfinite(m.K_se) || !std::isfinite(m.tau_se) || !std::isfinite(m.L_se))
        out() << "the data does not determine every parameter (standard error unknown, null in the JSON)"
              << (m.L_s < 1e-6 ? ": the delay went to zero" : "") << Qt::endl;
    out() << "residuals: RMSE " << QString::number(r.rmse, 'g', 3) << ", lag-1 autocorrelation "
          << QString::number(r.residual_lag1, 'f', 2);
    if (r.residual_lag1 > 0.5)
        out() << " (correlated: the standard errors assume white residuals and are optimistic)";
    out() << Qt::endl;

    const QJsonObject json = fopdtFitFileJson(r, p.values("in"), rows, skipped);
    if (!saveJsonFile(p.value("json"), json, &message))
        return fail(cmd, message, kRuntimeFailure);
    if (p.isSet("residuals") && !writeResiduals(p.value("residuals"), records, r, &message))
        return fail(cmd, message, kRuntimeFailure);
    out() << "wrote " << p.value("json") << (p.isSet("residuals") ? " and " + p.value("residuals") : QString()) << Qt::endl;
    return kOk;
}

}  // namespace finlab::cli
