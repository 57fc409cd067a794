#pragma once
// A session report (core/session/session_report.h) laid out as a PDF: title, facts, notes, the
// charts drawn by ui/plot/DataChartView, then the tables. Shared by the window's "Report…" and
// `finlab report`; needs a QApplication (the charts are widgets), offscreen is enough.
#include <QString>

namespace finlab {
struct SessionReport;
}

namespace finlab::ui {

// *pages: the number of pages written.
bool writeReportPdf(const SessionReport& report, const QString& path, int* pages, QString* error);

}  // namespace finlab::ui
