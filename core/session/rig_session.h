#pragma once
// The controller between the window and the rig: owns the Rig and its acquisition thread, keeps
// the plot history, records sessions and replays recorded files. Commands go to the rig through
// it; samples come back as batches, queued to this object's thread (the GUI thread), appended to
// the history and to the recording. No widgets: the GUI tests and the window share it.
#include <QElapsedTimer>
#include <QObject>
#include <functional>
#include <memory>
#include <optional>

#include "plot/plot_history.h"
#include "rig/acquisition.h"
#include "rig/rig.h"
#include "rig/rig_spec.h"
#include "rig/sim/sim_rig.h"
#include "session/session_recorder.h"

namespace finlab {

class AcquisitionThread;

// Builds (does not open) a rig; nullptr with *error set when it cannot. The application injects
// it, so hardware rigs come from the same factory the headless commands use.
// An experiment (sweep, step test, tracking run) driving the acquisition loop on its thread until
// it is done or `stop` becomes true; false with *error set when it failed.
using ExperimentJob = std::function<bool(AcquisitionLoop& loop, const std::atomic<bool>& stop, QString* error)>;

using RigFactory = std::function<std::unique_ptr<Rig>(const RigSpec& spec, const SimRigConfig& sim, QString* error)>;

class RigSession : public QObject {
    Q_OBJECT
public:
    explicit RigSession(RigFactory factory, QObject* parent = nullptr);
    ~RigSession() override;

    // Builds and opens the rig and starts acquiring, with a tare of `tare_s` seconds of still
    // tail first (0: none). Disconnects any previous rig first.
    bool connectRig(const RigSpec& spec, const SimRigConfig& sim, QString* error, double tare_s = 2.0);
    // Centres the tail, stops acquiring (keeping every sample already read), ends a recording
    // and closes the rig.
    void disconnectRig();
    bool isConnected() const { return rig_ != nullptr; }
    const RigSpec& spec() const { return spec_; }
    QString rigDescription() const;
    QJsonObject rigMetadata() const;
    RigLimits limits() const;
    StreamHealth health() const { return health_; }
    // Samples per second over the last second of arrivals.
    double measuredRateHz() const { return measured_rate_hz_; }

    // Checked against the rig's limits; during a tare it is held and sent when the tare ends.
    bool setWaveform(const TailWaveform& w, QString* error);
    // Stop flapping and centre the tail; aborts a running experiment. Safe without a rig.
    void stop();

    // Runs `job` on the acquisition thread; its samples reach the history and a recording as
    // usual. Refused without a rig, during a tare or while another experiment runs. The tail is
    // centred when it ends; experimentFinished follows on this object's thread. While it runs,
    // setWaveform and tare are refused: the experiment commands the tail.
    bool startExperiment(ExperimentJob job, QString* error);
    void abortExperiment();
    bool isExperimentRunning() const { return experiment_running_; }
    bool isFlapping() const { return flapping_; }
    bool isInOutage() const { return in_outage_; }  // a device is lost; waiting for it
    TailWaveform waveform() const { return waveform_; }
    // Centres the tail and averages `seconds` of still samples as the zero (on the acquisition
    // thread); flapping asked for meanwhile starts when it ends.
    void tare(double seconds = 2.0);
    bool isTaring() const { return taring_; }
    const TareOffsets& tareOffsets() const { return tare_; }
    void setSimSpeed(double speed);

    // Towing the rig through the tank at a constant speed for a time (a simulated current):
    // the simulator, or the hardware rig's UR5. Refused without such a rig, outside its limits
    // (speed, duration, the tank's length), during a tare, an outage or an experiment. STOP, a
    // tare, an outage, a failure and disconnecting stop it; it ends by itself after its time
    // (in sample time, so a simulator running faster than real time ends it sooner).
    bool canTow() const { return rig_ && rig_->canTow(); }
    bool tow(const TowCommand& tow, QString* error);
    void stopTow();
    bool isTowing() const { return towing_; }
    const TowCommand& towCommand() const { return tow_; }

    PlotHistory& history() { return history_; }
    const PlotHistory& history() const { return history_; }
    void clearHistory();

    // Records every sample from now on into a new session folder under base_dir.
    bool startRecording(const QString& base_dir, const QString& notes, const QJsonObject& parameters, QString* error);
    // `rows`, if given, gets how many samples the file holds: every one read until now.
    bool stopRecording(const QString& notes, QString* error, quint64* rows = nullptr);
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
    void experimentFinished(bool ok, const QString& message);
    // The rig lost its sensor or servo link (lost: the tail has been stopped; `message` says
    // what), or samples flow again (the tail stays centred). The session stays connected and
    // waits up to two minutes before it fails. During a sweep, which rides outages out, the same
    // (the sweep runs the interrupted test again); other experiments fail at an outage.
    void outageChanged(bool lost, const QString& message);
    void towingChanged(bool towing);

private:
    void takeBatch(std::vector<ProcessedSample> batch, const StreamHealth& health);
    void stopAcquisition();
    void finishTare(bool ok, const TareOffsets& tare, const QString& message);
    void noteOutage(bool lost, const QString& message, const StreamHealth& health);

    RigFactory factory_;
    RigSpec spec_;
    std::unique_ptr<Rig> rig_;
    std::unique_ptr<AcquisitionThread> thread_;
    ForceMapping mapping_;
    TareOffsets tare_;
    StreamHealth health_;
    TailWaveform waveform_;
    bool flapping_ = false;
    bool in_outage_ = false;
    bool taring_ = false;
    bool experiment_running_ = false;
    bool towing_ = false;
    TowCommand tow_;
    double tow_end_t_s_ = 0.0;  // sample time at which the rig ends the tow by itself
    double last_t_s_ = 0.0;     // of the newest sample
    void endTow();
    std::optional<TailWaveform> after_tare_;
    PlotHistory history_ = PlotHistory::forSamples();
    SessionRecorder recorder_;
    QString notes_;  // as given at the start: kept if the rig goes away mid-recording
    QString replay_path_;
    QElapsedTimer since_connect_;
    QElapsedTimer since_record_;
    QElapsedTimer rate_window_;
    quint64 rate_count_ = 0;
    double measured_rate_hz_ = 0.0;
};

}  // namespace finlab
