// The CSV reader on arbitrary bytes: it must refuse or read, never crash, and what it reads must
// be rectangular.
#include <QByteArray>
#include <cstdint>
#include <cstdlib>

#include "io/csv_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    finlab::CsvTable table;
    QString error;
    if (finlab::CsvTable::parse(bytes, QStringLiteral("fuzz.csv"), &table, &error)) {
        for (const auto& column : table.data)
            if (column.size() != table.rows())
                std::abort();
        if (table.data.size() != static_cast<std::size_t>(table.columns.size()))
            std::abort();
    } else if (error.isEmpty()) {
        std::abort();  // a refusal always says why
    }
    return 0;
}
