#include "experiments/sample_recorder.h"

#include <cmath>

#include "experiments/profile_runner.h"

namespace finlab {

SampleRecorder::SampleRecorder(SampleCsvWriter& writer, double rate_hz, QStringList extra_columns)
    : writer_(writer), flush_every_(static_cast<quint64>(std::max(1.0, rate_hz))), extras_(!extra_columns.isEmpty())
{
}

void SampleRecorder::consume(const ProcessedSample& s) { record(s, extras_ ? forceVectorColumns(s) : std::vector<double>{}); }

void SampleRecorder::record(const ProcessedSample& s, const std::vector<double>& extra)
{
    if (failed_)
        return;
    ProcessedSample row = s;
    row.raw.t_s = toMicro(s.raw.t_s);
    writer_.write(row, extra);
    if (writer_.rows() % flush_every_ == 0 && !writer_.flush(&error_))
        failed_ = true;
}

bool SampleRecorder::flush(QString* error)
{
    if (failed_) {
        *error = error_;
        return false;
    }
    if (!writer_.flush(&error_)) {
        failed_ = true;
        *error = error_;
        return false;
    }
    return true;
}

}  // namespace finlab
