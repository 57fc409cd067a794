// finlab plot: render columns of a CSV to PNG, SVG or PDF with the GUI's own plot code, no
// display needed (main() gives this command a QApplication on the offscreen platform).
#include <QFileInfo>

#include "command_line.h"
#include "commands.h"
#include "io/csv_table.h"
#include "plot/plot_history.h"
#include "plot/plot_view.h"

namespace finlab::cli {

int runPlot(const QStringList& args)
{
    const QString cmd = "plot";
    QCommandLineParser p;
    p.addOption({"in", "Input CSV (a samples CSV or any CSV with named columns).", "FILE.csv"});
    p.addOption({"x", "Column for the x axis, non-decreasing (default t_s).", "COL", "t_s"});
    p.addOption({"y", "Columns to plot, comma-separated.", "COL[,COL...]"});
    p.addOption({"out", "Output image: .png, .svg or .pdf.", "FILE"});
    p.addOption({"width", "Image width in pixels (points for PDF; default 1200).", "W"});
    p.addOption({"height", "Image height in pixels (points for PDF; default 700).", "H"});
    p.addOption({"title", "Plot title (default: the input file's name).", "T"});
    int code = 0;
    if (!parseOrExit(p, args, cmd, "Plot columns of a CSV to an image, as the GUI's plots draw them.", &code))
        return code;
    if (!p.isSet("in"))
        return fail(cmd, "--in: give the input CSV", kBadInput);
    if (!p.isSet("y"))
        return fail(cmd, "--y: give the columns to plot", kBadInput);
    if (!p.isSet("out"))
        return fail(cmd, "--out: give the output image (.png, .svg or .pdf)", kBadInput);
    const QString out_path = p.value("out");
    if (const QString clash = sameFileClash({{"--in", p.value("in")}, {"--out", out_path}}); !clash.isEmpty())
        return fail(cmd, clash, kBadInput);
    if (!ui::ChartView::imageSuffixes().contains(QFileInfo(out_path).suffix().toLower()))
        return fail(cmd, QStringLiteral("--out: %1 does not end in .png, .svg or .pdf").arg(out_path), kBadInput);
    qint64 width = 1200, height = 700;
    QString message;
    if (!integerOption(p, "width", &width, &message) || !integerOption(p, "height", &height, &message))
        return fail(cmd, message, kBadInput);
    if (width < 16 || width > 20000)
        return fail(cmd, QStringLiteral("--width: %1 is outside 16..20000").arg(width), kBadInput);
    if (height < 16 || height > 20000)
        return fail(cmd, QStringLiteral("--height: %1 is outside 16..20000").arg(height), kBadInput);

    CsvTable table;
    if (!CsvTable::read(p.value("in"), &table, &message))
        return fail(cmd, message, kBadInput);
    const QString x = p.value("x");
    if (table.column(x) < 0)
        return fail(cmd, QStringLiteral("--x: %1 has no column '%2' (columns: %3)").arg(p.value("in"), x, table.columns.join(", ")),
                    kBadInput);
    const auto& xs = table.values(x);
    for (std::size_t i = 1; i < xs.size(); ++i)
        if (!(xs[i] >= xs[i - 1]))
            return fail(cmd, QStringLiteral("--x: column '%1' of %2 decreases at data row %3").arg(x, p.value("in")).arg(i + 1),
                        kBadInput);
    QList<ui::SeriesSpec> series;
    for (const QString& y : p.value("y").split(',', Qt::SkipEmptyParts)) {
        if (table.column(y.trimmed()) < 0)
            return fail(cmd, QStringLiteral("--y: %1 has no column '%2' (columns: %3)").arg(p.value("in"), y, table.columns.join(", ")),
                        kBadInput);
        series.append({y.trimmed(), y.trimmed()});
    }
    if (series.isEmpty())
        return fail(cmd, "--y: give at least one column", kBadInput);

    const PlotHistory history = PlotHistory::fromTable(table);
    ui::PlotView view;
    view.setSource(&history, x, series);
    view.setWindowSeconds(0.0);  // the whole file
    view.setAxisTitles(x, series.size() == 1 ? series.front().column : QString());
    view.setTitle(p.isSet("title") ? p.value("title") : QFileInfo(p.value("in")).fileName());
    if (!view.exportImage(out_path, QSize(int(width), int(height)), &message))
        return fail(cmd, message, kRuntimeFailure);
    out() << "plotted " << series.size() << " column(s), " << history.rows() << " rows, to " << out_path << " ("
          << width << " x " << height << ")" << Qt::endl;
    return kOk;
}

}  // namespace finlab::cli
