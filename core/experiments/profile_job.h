#pragma once
// One modulated run or step test into its folder: tare, DIR/metadata.json, DIR/samples.csv
// (standard columns, then magnitude_cycle_N and angle_cycle_deg) while the profile drives the
// tail. `finlab modulate`, `finlab step` and the GUI's wizards share it, so `finlab fit-step`
// and `finlab fit` read what either wrote.
#include <QJsonObject>
#include <QString>
#include <atomic>
#include <functional>
#include <vector>

#include "experiments/profile_runner.h"
#include "rig/acquisition.h"

namespace finlab {

struct ProfileJobSpec {
    QString command;        // "modulate" or "step", written into metadata.json
    QString dir;            // created if missing
    QJsonObject rig_options;  // rigOptionsRecord(...)
    QJsonObject parameters;   // the profile's toJson()
    std::function<TailWaveform(double)> profile;
    double duration_s = 0.0;
    double tare_s = 2.0;
};

class ProfileJob {
public:
    explicit ProfileJob(ProfileJobSpec spec) : spec_(std::move(spec)) {}

    // They see every sample of the run, on the loop's thread (meters, the GUI's live view).
    void addConsumer(SampleConsumer* c) { consumers_.push_back(c); }

    // Drives the loop for the profile (or until *stop); the tail is centred at the end. False
    // with *error on a device, command or I/O failure; the samples so far stay in the file. A
    // device lost during the tare is waited out (up to two minutes of 1 s reads) and the tare
    // taken again; one lost during the run ends it. A stop during the tare (waiting or not) is
    // an abort with no files written. A folder that already holds a session (sessionFileIn) is
    // refused before the tare, with nothing written.
    bool run(AcquisitionLoop& loop, const std::atomic<bool>* stop, QString* error);

    // After run().
    bool aborted() const { return aborted_; }
    // False when the run ended before its samples file was opened (an abort during the tare).
    bool hasSamplesFile() const { return has_samples_file_; }
    quint64 rows() const { return rows_; }
    QString samplesPath() const;
    const ProfileJobSpec& spec() const { return spec_; }

private:
    ProfileJobSpec spec_;
    std::vector<SampleConsumer*> consumers_;
    bool aborted_ = false;
    bool has_samples_file_ = false;
    quint64 rows_ = 0;
};

}  // namespace finlab
