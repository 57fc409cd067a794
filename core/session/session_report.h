#pragma once
// What the report of a session says, assembled from its folder alone: the facts (kind, status,
// rig, fin, times, parameters), the notes, tables and charts. A value type; ui/sessions renders
// it to PDF, for the window's "Report…" and for `finlab report`.
//   recording, step, modulated: force traces and a table of each signal's statistics
//   sweep: the best regime, the controllable range, forward force against f for each a (at the
//          best regime's b), and the table of every test
//   tracking: reference against measured force, and the metrics
#include <QString>
#include <QStringList>
#include <utility>
#include <vector>

#include "plot/chart_data.h"
#include "session/session_info.h"

namespace finlab {

struct ReportTable {
    QString title;
    QStringList columns;
    std::vector<QStringList> rows;
};

struct SessionReport {
    QString title;
    std::vector<std::pair<QString, QString>> facts;
    QString notes;
    std::vector<ReportTable> tables;
    std::vector<ChartData> charts;
};

// Traces are reduced to at most this many points per series (first, min, max, last per column).
inline constexpr int kReportTraceColumns = 800;

bool buildSessionReport(const SessionInfo& info, SessionReport* report, QString* error);

}  // namespace finlab
