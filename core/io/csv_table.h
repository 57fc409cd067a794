#pragma once
// Reading the CSVs FinLab writes, and any CSV with named columns: `#` metadata lines
// ("# key: value"), one header row, numeric cells. Empty cells read as NaN; text where a number
// belongs is refused with the file and line.
//
// A file FinLab wrote ("# software: FinLab ...") whose last line has no line end was cut short
// while being written (the program was killed, the disk filled): that one torn line is left out
// and `torn_last_line` says so; everything before it reads as usual. FinLab writes whole lines
// only, so no other line can be torn. In other files a last line without a line end is an
// ordinary row (editors often leave the final newline out).
#include <QMap>
#include <QString>
#include <QStringList>
#include <vector>

namespace finlab {

struct CsvTable {
    QString path;
    QMap<QString, QString> meta;
    QStringList columns;
    std::vector<std::vector<double>> data;  // data[column][row]
    bool torn_last_line = false;            // a FinLab file's unfinished last line was left out

    int column(const QString& name) const { return columns.indexOf(name); }
    std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
    const std::vector<double>& values(const QString& name) const { return data.at(column(name)); }

    static bool read(const QString& path, CsvTable* out, QString* error);
    // The same from bytes in memory; `name` stands for the file in messages.
    static bool parse(const QByteArray& bytes, const QString& name, CsvTable* out, QString* error);
};

}  // namespace finlab
