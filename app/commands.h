#pragma once
// The headless commands of `finlab`. Each takes its full argument list (args[0] = program name)
// and returns the process exit code.
#include <QStringList>
#include <vector>

namespace finlab::cli {

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& args);
};

const std::vector<Command>& commands();
const Command* findCommand(const QString& name);

int runRecord(const QStringList& args);
int runProbe(const QStringList& args);
int runSweep(const QStringList& args);
int runModulate(const QStringList& args);
int runStep(const QStringList& args);
int runFit(const QStringList& args);
int runFitStep(const QStringList& args);
int runPlot(const QStringList& args);
int runTune(const QStringList& args);
int runTrack(const QStringList& args);
int runReport(const QStringList& args);

}  // namespace finlab::cli
