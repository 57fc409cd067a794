#pragma once
// Writes an experiment's samples to its samples CSV as they arrive; flushes once a second of
// samples so a crash loses little. Shared by the headless commands and the GUI's wizards.
#include <QStringList>
#include <vector>

#include "io/sample_csv.h"
#include "rig/acquisition.h"

namespace finlab {

class SampleRecorder final : public SampleConsumer {
public:
    SampleRecorder(SampleCsvWriter& writer, double rate_hz, QStringList extra_columns = {});
    // Standard columns, then the cycle means' magnitude and angle when extra columns were given.
    void consume(const ProcessedSample& s) override;
    // Standard columns, then `extra`.
    void record(const ProcessedSample& s, const std::vector<double>& extra);
    bool flush(QString* error);
    bool failed() const { return failed_; }
    const QString& error() const { return error_; }

private:
    SampleCsvWriter& writer_;
    quint64 flush_every_;
    bool extras_;
    bool failed_ = false;
    QString error_;
};

}  // namespace finlab
