#include "io/csv_writer.h"

#include <charconv>
#include <cmath>

namespace finlab {

CsvWriter::~CsvWriter() { close(); }

bool CsvWriter::open(const QString& path, QString* error, bool append)
{
    path_ = path;
    file_.setFileName(path);
    const auto mode = append ? (QIODevice::WriteOnly | QIODevice::Append) : (QIODevice::WriteOnly | QIODevice::Truncate);
    if (!file_.open(mode)) {
        if (error) *error = QStringLiteral("%1: cannot open for writing: %2").arg(path, file_.errorString());
        return false;
    }
    return true;
}

void CsvWriter::writeMeta(const QString& key, const QString& value)
{
    QString v = value;
    v.replace(QLatin1Char('\n'), QLatin1Char(' '));
    buffer_ += ("# " + key + ": " + v + "\n").toStdString();
}

void CsvWriter::writeHeader(const QStringList& columns) { buffer_ += (columns.join(QLatin1Char(',')) + "\n").toStdString(); }

void CsvWriter::appendNumber(std::string& line, double v)
{
    if (!std::isfinite(v))
        return;
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, r.ptr);
}

void CsvWriter::writeRow(const std::vector<double>& values)
{
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) buffer_ += ',';
        appendNumber(buffer_, values[i]);
    }
    buffer_ += '\n';
    if (buffer_.size() > (1u << 16))
        flush();
}

bool CsvWriter::flush(QString* error)
{
    if (!file_.isOpen())
        return false;
    if (!buffer_.empty()) {
        const qint64 n = file_.write(buffer_.data(), static_cast<qint64>(buffer_.size()));
        if (n != static_cast<qint64>(buffer_.size())) {
            if (error) *error = QStringLiteral("%1: write failed: %2").arg(path_, file_.errorString());
            return false;
        }
        buffer_.clear();
    }
    if (!file_.flush()) {
        if (error) *error = QStringLiteral("%1: write failed: %2").arg(path_, file_.errorString());
        return false;
    }
    return true;
}

bool CsvWriter::close(QString* error)
{
    if (!file_.isOpen())
        return true;
    const bool ok = flush(error);
    file_.close();
    return ok;
}

}  // namespace finlab
