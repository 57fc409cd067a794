// finlab-bench: each performance target measured against its baseline in the same run.
//   finlab-bench [--json FILE] [--quick]
#include <QApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>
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
    QString json_path;
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == "--quick") options.quick = true;
        else if (args[i] == "--json" && i + 1 < args.size()) json_path = args[++i];
        else if (args[i] == "--help" || args[i] == "-h") {
            out << "Usage: finlab-bench [--json FILE] [--quick]\n";
            return 0;
        } else {
            err << "finlab-bench: unknown argument '" << args[i] << "' (see --help)\n";
            return 2;
        }
    }

    std::vector<Metric> all;
    for (auto* group : {streamMetrics, pipelineMetrics, simulatorMetrics, plotMetrics, experimentMetrics, controlMetrics})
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
