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
    if (!p.waitForFinished(timeout_ms)) {
        // Says which: the binary did not start (e.g. being relinked), or it ran past the timeout.
        const bool started = p.error() != QProcess::FailedToStart;
        qFatal("finlab %s %s: %s", qPrintable(args.join(' ')),
               started ? qPrintable(QStringLiteral("did not finish in %1 ms").arg(timeout_ms)) : "did not start",
               qPrintable(p.errorString()));
    }
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace finlab::testing
