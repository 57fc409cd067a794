#pragma once
// Streaming CSV: `#` metadata lines, one header row with units in the names, then rows. Rows are
// flushed by the caller at its own pace (a recorder flushes often, so a crash loses little).
#include <QFile>
#include <QString>
#include <QStringList>
#include <cmath>
#include <string>
#include <vector>

namespace finlab {

// Times and derived forces go into FinLab's CSVs to the micro-unit (µs, µN): far below what the
// sensor resolves, no float dust, and what anything that compares live values with a file's
// must round to as well.
inline double toMicro(double v) { return std::round(v * 1e6) / 1e6; }

class CsvWriter {
public:
    CsvWriter() = default;
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    // Creates or truncates `path` (append = false) or appends to it.
    bool open(const QString& path, QString* error, bool append = false);
    void writeMeta(const QString& key, const QString& value);
    void writeHeader(const QStringList& columns);
    // NaN is written as an empty cell.
    void writeRow(const std::vector<double>& values);
    bool flush(QString* error = nullptr);
    bool close(QString* error = nullptr);
    bool isOpen() const { return file_.isOpen(); }
    const QString& path() const { return path_; }

    // Shortest text that reads back to the same double.
    static void appendNumber(std::string& line, double v);

private:
    QFile file_;
    QString path_;
    std::string buffer_;
};

}  // namespace finlab
