#include "sessions/report_pdf.h"

#include <QFile>
#include <QFileInfo>
#include <QPageLayout>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include "plot/data_chart_view.h"
#include "session/session_report.h"

namespace finlab::ui {

namespace {

// Layout units: CSS pixels (96 per inch), as QTextDocument lays out HTML.
constexpr double kPixelsPerPoint = 96.0 / 72.0;
const QSize kChartPixels(760, 380);  // about the text width: fonts print at their size

QString esc(const QString& s) { return s.toHtmlEscaped(); }

QString tableHtml(const ReportTable& t)
{
    QString html = QStringLiteral("<h2>%1</h2><table border='1' cellspacing='0' cellpadding='3' width='100%'><tr>").arg(esc(t.title));
    for (const QString& c : t.columns)
        html += QStringLiteral("<th bgcolor='#e8eef5' align='left'>%1</th>").arg(esc(c));
    html += "</tr>";
    for (const QStringList& row : t.rows) {
        html += "<tr>";
        for (const QString& cell : row)
            html += QStringLiteral("<td>%1</td>").arg(esc(cell));
        html += "</tr>";
    }
    return html + "</table>";
}

}  // namespace

bool writeReportPdf(const SessionReport& report, const QString& path, int* pages, QString* error)
{
    {
        QFile probe(path);  // QPdfWriter says nothing when it cannot write; ask first
        if (!probe.open(QIODevice::WriteOnly)) {
            *error = QStringLiteral("%1: cannot write (%2)").arg(path, probe.errorString());
            return false;
        }
    }
    QPdfWriter pdf(path);
    pdf.setTitle(report.title);
    pdf.setCreator(QStringLiteral("FinLab"));
    pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(15, 15, 15, 15),
                                  QPageLayout::Millimeter));
    const QSizeF page_points = pdf.pageLayout().paintRect(QPageLayout::Point).size();

    QTextDocument doc;
    doc.setDefaultStyleSheet(QStringLiteral("body { font-size: 9pt; } h1 { font-size: 15pt; } h2 { font-size: 11pt; }"
                                            " th, td { font-size: 8pt; }"));
    const double text_width = page_points.width() * kPixelsPerPoint;
    QString html = QStringLiteral("<h1>%1</h1><table cellspacing='0' cellpadding='2'>").arg(esc(report.title));
    for (const auto& [key, value] : report.facts)
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(esc(key), esc(value));
    html += "</table>";
    html += QStringLiteral("<h2>Notes</h2><p>%1</p>")
                .arg(report.notes.trimmed().isEmpty() ? QStringLiteral("<i>none</i>") : esc(report.notes).replace('\n', "<br>"));
    for (std::size_t i = 0; i < report.charts.size(); ++i) {
        DataChartView view;
        view.setData(report.charts[i]);
        const QString name = QStringLiteral("chart%1.png").arg(i);
        doc.addResource(QTextDocument::ImageResource, QUrl(name), view.toImage(kChartPixels, 2.5));
        html += QStringLiteral("<p><img src='%1' width='%2' height='%3'></p>")
                    .arg(name)
                    .arg(int(text_width))
                    .arg(int(text_width * kChartPixels.height() / kChartPixels.width()));
    }
    for (const ReportTable& t : report.tables)
        html += tableHtml(t);
    doc.setHtml(html);
    doc.setPageSize(page_points * kPixelsPerPoint);
    doc.print(&pdf);
    *pages = doc.pageCount();
    if (QFileInfo(path).size() == 0) {
        *error = QStringLiteral("%1: cannot write the report").arg(path);
        return false;
    }
    return true;
}

}  // namespace finlab::ui
