// finlab-bench: each performance target measured against its baseline in the same run.
//   finlab-bench [--json FILE] [--quick] [--group NAME]
#include <QApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>
#include <algorithm>
#include <cstdio>

#include "bench_metric.h"

using namespace finlab::bench;

int main(int argc, char** argv)
{
    // The plot figures render Qt Charts offscreen: no display is needed or used.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const QStringList args = QApplication::arguments();
    QTextStream out(stdout), err(stderr);
    BenchOptions options;
    QString json_path, only_group;
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == "--quick") options.quick = true;
        else if (args[i] == "--json" && i + 1 < args.size()) json_path = args[++i];
        else if (args[i] == "--group" && i + 1 < args.size()) only_group = args[++i];
        else if (args[i] == "--help" || args[i] == "-h") {
            out << "Usage: finlab-bench [--json FILE] [--quick] [--group NAME]\n"
                   "  --group runs one group of figures:\n"
                   "    stream       pipeline_realtime_factor\n"
                   "    pipeline     pipeline_vs_naive_window\n"
                   "    sim          sim_realtime_factor\n"
                   "    plot         plot_decimated_vs_all, plot_1h_vs_10s, memory_per_sample_ratio\n"
                   "    experiments  adaptive_test_share\n"
                   "    control      tracking_rmse_ratio, latency_p99_share\n";
            return 0;
        } else {
            err << "finlab-bench: unknown argument '" << args[i] << "' (see --help)\n";
            return 2;
        }
    }

    using Group = std::vector<Metric> (*)(const BenchOptions&);
    const std::vector<std::pair<QString, Group>> groups = {
        {"stream", streamMetrics}, {"pipeline", pipelineMetrics}, {"sim", simulatorMetrics},
        {"plot", plotMetrics},     {"experiments", experimentMetrics}, {"control", controlMetrics}};
    if (!only_group.isEmpty() && std::none_of(groups.begin(), groups.end(), [&](const auto& g) { return g.first == only_group; })) {
        err << "finlab-bench: --group: no group '" << only_group << "' (see --help)\n";
        return 2;
    }
    std::vector<Metric> all;
    for (const auto& [group_name, group] : groups) {
        if (!only_group.isEmpty() && group_name != only_group)
            continue;
        for (const Metric& m : group(options)) {
            all.push_back(m);
            out << QString("%1 %2 %3 ratio %4 (%5 %6) %7\n")
                       .arg(m.name, -28)
                       .arg(QString::number(m.value, 'g', 4), 10)
                       .arg(QString::number(m.baseline, 'g', 4), 10)
                       .arg(QString::number(m.ratio, 'g', 4), 9)
                       .arg(m.at_least ? ">=" : "<=")
                       .arg(m.target)
                       .arg(m.met() ? "met" : "MISSED");
            out.flush();
        }
    }

    if (!json_path.isEmpty()) {
        QJsonObject metrics;
        for (const Metric& m : all)
            metrics[m.name] = QJsonObject{{"value", m.value}, {"baseline", m.baseline}, {"ratio", m.ratio},
                                          {"target", m.target}, {"at_least", m.at_least}, {"met", m.met()},
                                          {"unit", m.unit}, {"note", m.note}};
        QSaveFile f(json_path);
        if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(QJsonObject{{"metrics", metrics}}).toJson()) < 0 || !f.commit()) {
            err << "finlab-bench: " << json_path << ": cannot write: " << f.errorString() << "\n";
            return 1;
        }
    }
    return 0;
}
