#pragma once
// The samples CSV of `finlab record`, of GUI recordings and of every experiment session.
#include <QJsonObject>

#include "io/csv_writer.h"
#include "rig/force_mapping.h"
#include "rig/sample.h"

namespace finlab {

// t_s, fx_N..mz_Nm (as read, before tare), theta_deg, a_deg, b_deg, f_Hz, forward_N, lateral_N
// (tared and mapped), forward_cycle_N, lateral_cycle_N (empty until the first whole cycle).
QStringList sampleCsvColumns();

struct SampleCsvHeader {
    QJsonObject rig;  // the rig's metadata()
    ForceMapping mapping;
    TareOffsets tare;
    QJsonObject parameters;  // what the run was asked to do
};

class SampleCsvWriter {
public:
    bool open(const QString& path, const SampleCsvHeader& header, QString* error);
    // The same file with more columns after the standard ones (e.g. an experiment's force
    // magnitude and angle); write them with write(s, extra).
    bool open(const QString& path, const SampleCsvHeader& header, const QStringList& extra_columns, QString* error);
    void write(const ProcessedSample& s);
    void write(const ProcessedSample& s, const std::vector<double>& extra);
    bool flush(QString* error = nullptr) { return csv_.flush(error); }
    bool close(QString* error = nullptr) { return csv_.close(error); }
    quint64 rows() const { return rows_; }

private:
    CsvWriter csv_;
    std::vector<double> row_;
    quint64 rows_ = 0;
};

}  // namespace finlab
