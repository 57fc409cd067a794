#pragma once
// Streaming CSV: `#` metadata lines, one header row with units in the names, then rows. Rows are
// flushed by the caller at its own pace (a recorder flushes often, so a crash loses little).
#include <QFile>
#include <QString>
#include <QStringList>
#include <string>
#include <vector>

namespace finlab {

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
