#pragma once
// Runs the real `finlab` binary as an operator would, for the command-line tests. FINLAB_BIN is
// defined for every test by finlab_add_test().
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtGlobal>

namespace finlab::testing {

struct Run {
    int code = -1;
    QString out, err;
};

inline Run runFinlab(const QStringList& args, int timeout_ms = 60000)
{
    QProcess p;
    p.start(FINLAB_BIN, args);
    if (!p.waitForFinished(timeout_ms))
        qFatal("finlab %s did not finish", qPrintable(args.join(' ')));
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace finlab::testing
