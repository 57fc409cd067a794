// finlab report: the PDF report of a session folder (recording, sweep, step, modulated or
// tracking run), the same as the window's Sessions > Report… (main() gives this command a
// QApplication on the offscreen platform: the charts are drawn by the GUI's plot classes).
#include <QFileInfo>

#include "command_line.h"
#include "commands.h"
#include "session/session_info.h"
#include "session/session_report.h"
#include "sessions/report_pdf.h"

namespace finlab::cli {

int runReport(const QStringList& args)
{
    const QString cmd = "report";
    QCommandLineParser p;
    p.addOption({"in", "Session folder.", "DIR"});
    p.addOption({"out", "Output PDF.", "FILE.pdf"});
    int code = 0;
    if (!parseOrExit(p, args, cmd, "Write the PDF report of a session: metadata, notes, plots and tables.", &code))
        return code;
    if (!p.isSet("in"))
        return fail(cmd, "--in: give the session folder", kBadInput);
    if (!p.isSet("out"))
        return fail(cmd, "--out: give the output PDF", kBadInput);
    const QString out_path = p.value("out");
    if (QFileInfo(out_path).suffix().toLower() != QLatin1String("pdf"))
        return fail(cmd, QStringLiteral("--out: %1 does not end in .pdf").arg(out_path), kBadInput);
    SessionInfo info;
    QString message;
    if (!readSessionInfo(p.value("in"), &info, &message))
        return fail(cmd, "--in: " + message, kBadInput);
    SessionReport report;
    if (!buildSessionReport(info, &report, &message))
        return fail(cmd, message, kBadInput);
    int pages = 0;
    if (!ui::writeReportPdf(report, out_path, &pages, &message))
        return fail(cmd, message, kRuntimeFailure);
    out() << "wrote the " << sessionKindName(info.kind) << " report of " << info.dir << " to " << out_path << " ("
          << pages << (pages == 1 ? " page)" : " pages)") << Qt::endl;
    return kOk;
}

}  // namespace finlab::cli
