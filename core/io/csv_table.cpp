#include "io/csv_table.h"

#include <QFile>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace finlab {

namespace {
bool parseCell(const char* begin, const char* end, double* v)
{
    while (begin < end && (*begin == ' ' || *begin == '\t')) ++begin;
    while (end > begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r')) --end;
    if (begin == end) {
        *v = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    if (*begin == '+') ++begin;
    const auto r = std::from_chars(begin, end, *v);
    // An infinity is a broken value, never a measurement, so it is refused as text is (a NaN
    // reads as an empty cell).
    return r.ec == std::errc() && r.ptr == end && !std::isinf(*v);
}
}  // namespace

bool CsvTable::read(const QString& path, CsvTable* out, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = QStringLiteral("%1: cannot open: %2").arg(path, file.errorString());
        return false;
    }
    return parse(file.readAll(), path, out, error);
}

bool CsvTable::parse(const QByteArray& bytes, const QString& path, CsvTable* out, QString* error)
{
    CsvTable t;
    t.path = path;
    int line_no = 0;
    bool have_header = false;
    qsizetype pos = bytes.startsWith("\xEF\xBB\xBF") ? 3 : 0;  // a UTF-8 byte-order mark (spreadsheets write one)
    while (pos < bytes.size()) {
        qsizetype nl = bytes.indexOf('\n', pos);
        const bool unterminated = nl < 0;
        if (nl < 0) nl = bytes.size();
        const QByteArray line = bytes.mid(pos, nl - pos);
        pos = nl + 1;
        ++line_no;
        QByteArray trimmed = line.trimmed();
        if (trimmed.isEmpty())
            continue;
        if (unterminated && have_header && t.meta.value(QStringLiteral("software")).startsWith(QLatin1String("FinLab "))) {
            t.torn_last_line = true;
            break;
        }
        if (trimmed.startsWith('#')) {
            const QString text = QString::fromUtf8(trimmed.mid(1)).trimmed();
            const int colon = text.indexOf(QLatin1Char(':'));
            if (colon > 0)
                t.meta.insert(text.left(colon).trimmed(), text.mid(colon + 1).trimmed());
            continue;
        }
        if (!have_header) {
            for (const QByteArray& name : trimmed.split(',')) {
                const QString column = QString::fromUtf8(name.trimmed());
                if (column.isEmpty() || t.columns.contains(column)) {
                    if (error) *error = QStringLiteral("%1:%2: the header has an empty or repeated column name '%3'").arg(path).arg(line_no).arg(column);
                    return false;
                }
                t.columns << column;
            }
            t.data.assign(t.columns.size(), {});
            have_header = true;
            continue;
        }
        const char* p = trimmed.constData();
        const char* end = p + trimmed.size();
        int col = 0;
        for (;;) {
            const char* comma = std::find(p, end, ',');
            if (col >= t.columns.size()) {
                if (error) *error = QStringLiteral("%1:%2: more cells than the %3 columns of the header").arg(path).arg(line_no).arg(t.columns.size());
                return false;
            }
            double v;
            if (!parseCell(p, comma, &v)) {
                if (error) *error = QStringLiteral("%1:%2: column '%3': '%4' is not a number")
                                       .arg(path).arg(line_no).arg(t.columns[col], QString::fromUtf8(p, comma - p).trimmed());
                return false;
            }
            t.data[col].push_back(v);
            ++col;
            if (comma == end) break;
            p = comma + 1;
        }
        if (col != t.columns.size()) {
            if (error) *error = QStringLiteral("%1:%2: %3 cells where the header has %4 columns").arg(path).arg(line_no).arg(col).arg(t.columns.size());
            return false;
        }
    }
    if (!have_header) {
        if (error) *error = QStringLiteral("%1: no header row").arg(path);
        return false;
    }
    *out = std::move(t);
    return true;
}

}  // namespace finlab
