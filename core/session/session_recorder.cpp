#include "session/session_recorder.h"

#include <QDir>
#include <QFile>
#include <cmath>

#include "session/session_folder.h"

namespace finlab {

bool SessionRecorder::start(const QString& base_dir, const SampleCsvHeader& header, const QString& notes,
                            QString* error)
{
    if (open_) {
        *error = QStringLiteral("a recording is already running in %1").arg(folder_);
        return false;
    }
    const QString folder = makeSessionFolder(base_dir, QString(), error);
    if (folder.isEmpty())
        return false;
    folder_ = folder;
    const double rate = header.rig.value("sample_rate_Hz").toDouble(100.0);
    flush_every_ = static_cast<quint64>(std::max(1.0, rate));
    writer_ = std::make_unique<SampleCsvWriter>();
    if (!writer_->open(csvPath(), header, error) || !writeNotes(notes, error))
        return false;
    open_ = true;
    return true;
}

QString SessionRecorder::csvPath() const { return QDir(folder_).filePath(QStringLiteral("samples.csv")); }

bool SessionRecorder::write(const ProcessedSample& s, QString* error)
{
    if (!open_)
        return true;
    if (writer_->rows() == 0)
        t0_ = s.raw.t_s;
    ProcessedSample row = s;
    row.raw.t_s = toMicro(s.raw.t_s - t0_);  // as finlab record
    writer_->write(row);
    return writer_->rows() % flush_every_ != 0 || writer_->flush(error);
}

bool SessionRecorder::stop(const QString& notes, QString* error)
{
    if (!open_)
        return true;
    open_ = false;
    const bool closed = writer_->close(error);
    return writeNotes(notes, error) && closed;
}

bool SessionRecorder::writeNotes(const QString& notes, QString* error) const
{
    QFile f(QDir(folder_).filePath(QStringLiteral("notes.txt")));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text) || f.write(notes.toUtf8()) < 0) {
        *error = QStringLiteral("%1: %2").arg(f.fileName(), f.errorString());
        return false;
    }
    return true;
}

}  // namespace finlab
