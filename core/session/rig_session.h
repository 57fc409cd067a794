#pragma once
// The controller between the window and the rig: owns the Rig and its acquisition thread, keeps
// the plot history, records sessions and replays recorded files. Commands go to the rig through
// it; samples come back as batches, queued to this object's thread (the GUI thread), appended to
// the history and to the recording. No widgets: the GUI tests and the window share it.
#include <QElapsedTimer>
#include <QObject>
#include <functional>
#include <memory>

#include "plot/plot_history.h"
#include "rig/rig.h"
#include "rig/rig_spec.h"
#include "rig/sim/sim_rig.h"
#include "session/session_recorder.h"

namespace finlab {

class AcquisitionThread;

// Builds (does not open) a rig; nullptr with *error set when it cannot. The application injects
// it, so hardware rigs come from the same factory the headless commands use.
using RigFactory = std::function<std::unique_ptr<Rig>(const RigSpec& spec, const SimRigConfig& sim, QString* error)>;

class RigSession : public QObject {
    Q_OBJECT
public:
    explicit RigSession(RigFactory factory, QObject* parent = nullptr);
    ~RigSession() override;

    // Builds and opens the rig and starts acquiring. Disconnects any previous rig first.
    bool connectRig(const RigSpec& spec, const SimRigConfig& sim, QString* error);
    // Centres the tail, stops acquiring (keeping every sample already read) and closes the rig.
    void disconnectRig();
    bool isConnected() const { return rig_ != nullptr; }
    const RigSpec& spec() const { return spec_; }
    QString rigDescription() const;
    QJsonObject rigMetadata() const;
    RigLimits limits() const;
    StreamHealth health() const { return health_; }
    // Samples per second over the last second of arrivals.
    double measuredRateHz() const { return measured_rate_hz_; }

    bool setWaveform(const TailWaveform& w, QString* error);
    // Stop flapping and centre the tail. Safe without a rig.
    void stop();
    bool isFlapping() const { return flapping_; }
    TailWaveform waveform() const { return waveform_; }
    void tare(double seconds = 2.0);
    const TareOffsets& tareOffsets() const { return tare_; }
    void setSimSpeed(double speed);

    PlotHistory& history() { return history_; }
    const PlotHistory& history() const { return history_; }
    void clearHistory();

    // Records every sample from now on into a new session folder under base_dir.
    bool startRecording(const QString& base_dir, const QString& notes, const QJsonObject& parameters, QString* error);
    bool stopRecording(const QString& notes, QString* error);
    bool isRecording() const { return recorder_.isOpen(); }
    const QString& recordingFolder() const { return recorder_.folder(); }
    QString recordingCsv() const { return recorder_.csvPath(); }
    quint64 recordedRows() const { return recorder_.rows(); }
    // Seconds since the recording started, or since connecting when not recording.
    double elapsedSeconds() const;

    // Disconnects and loads a recorded samples CSV (or any CSV with a t_s column) into the history.
    bool openReplay(const QString& csv_path, QString* error);
    const QString& replayPath() const { return replay_path_; }

signals:
    void connectionChanged(bool connected);
    void samplesAdded(qsizetype count);
    void historyReset();
    void healthUpdated();
    void flappingChanged(bool flapping);
    void tareFinished(bool ok, const QString& message);
    void recordingChanged(bool recording);
    // A device error or a failed write: the tail has been centred; the message says what failed.
    void failed(const QString& message);

private:
    void takeBatch(std::vector<ProcessedSample> batch, const StreamHealth& health);
    void stopAcquisition();

    RigFactory factory_;
    RigSpec spec_;
    std::unique_ptr<Rig> rig_;
    std::unique_ptr<AcquisitionThread> thread_;
    ForceMapping mapping_;
    TareOffsets tare_;
    StreamHealth health_;
    TailWaveform waveform_;
    bool flapping_ = false;
    PlotHistory history_ = PlotHistory::forSamples();
    SessionRecorder recorder_;
    QString replay_path_;
    QElapsedTimer since_connect_;
    QElapsedTimer since_record_;
    QElapsedTimer rate_window_;
    quint64 rate_count_ = 0;
    double measured_rate_hz_ = 0.0;
};

}  // namespace finlab
