#pragma once
// A recording session: a folder named after its start time under the chosen base folder, with
// samples.csv (the same samples CSV as `finlab record`, via SampleCsvWriter) and notes.txt.
// Times in the CSV start at 0 at the first recorded sample, as in `finlab record`.
#include <QString>
#include <memory>

#include "io/sample_csv.h"

namespace finlab {

class SessionRecorder {
public:
    // Creates the folder and opens the CSV. Refuses when a session is already open.
    bool start(const QString& base_dir, const SampleCsvHeader& header, const QString& notes, QString* error);
    // Writes one sample; flushes about once a second of samples so a crash loses little.
    bool write(const ProcessedSample& s, QString* error);
    // Closes the CSV and writes the notes as they are now (they may be edited while recording).
    bool stop(const QString& notes, QString* error);

    bool isOpen() const { return open_; }
    const QString& folder() const { return folder_; }
    QString csvPath() const;
    quint64 rows() const { return writer_ ? writer_->rows() : 0; }

private:
    bool writeNotes(const QString& notes, QString* error) const;

    std::unique_ptr<SampleCsvWriter> writer_;
    QString folder_;
    bool open_ = false;
    double t0_ = 0.0;
    quint64 flush_every_ = 100;
};

}  // namespace finlab
