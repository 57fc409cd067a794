#include "session/rig_session.h"

#include <QCoreApplication>
#include <QPointer>
#include <utility>

#include "io/csv_table.h"
#include "session/acquisition_thread.h"

namespace finlab {

RigSession::RigSession(RigFactory factory, QObject* parent) : QObject(parent), factory_(std::move(factory)) {}

RigSession::~RigSession()
{
    QString ignored;
    disconnectRig();
    recorder_.stop({}, &ignored);
}

bool RigSession::connectRig(const RigSpec& spec, const SimRigConfig& sim, QString* error, double tare_s)
{
    disconnectRig();
    std::unique_ptr<Rig> rig = factory_(spec, sim, error);
    if (!rig)
        return false;
    if (!rig->open(error))
        return false;
    spec_ = spec;
    rig_ = std::move(rig);
    mapping_.bar_length_m = sim.sensor.bar_length_m;
    tare_ = TareOffsets{};
    last_t_s_ = 0.0;  // a new rig's clock starts again
    replay_path_.clear();
    clearHistory();
    QPointer<RigSession> self(this);
    thread_ = std::make_unique<AcquisitionThread>(
        *rig_, mapping_,
        [self](std::vector<ProcessedSample> batch, StreamHealth health) {
            QMetaObject::invokeMethod(self, [self, batch = std::move(batch), health]() mutable {
                if (self) self->takeBatch(std::move(batch), health);
            }, Qt::QueuedConnection);
        },
        [self](bool ok, TareOffsets tare, QString message) {
            QMetaObject::invokeMethod(self, [self, ok, tare, message] {
                if (!self) return;
                self->finishTare(ok, tare, message);
            }, Qt::QueuedConnection);
        },
        [self](QString message) {
            QMetaObject::invokeMethod(self, [self, message] {
                if (!self) return;
                self->disconnectRig();
                emit self->failed(message);
            }, Qt::QueuedConnection);
        });
    thread_->setOutageNotice([self](bool lost, QString message, StreamHealth health) {
        QMetaObject::invokeMethod(self, [self, lost, message, health] {
            if (self) self->noteOutage(lost, message, health);
        }, Qt::QueuedConnection);
    });
    if (tare_s > 0.0) {
        // Asked before the thread starts, so no sample is taken before the tare.
        taring_ = true;
        thread_->requestTare(tare_s);
    }
    thread_->start();
    since_connect_.start();
    rate_window_.start();
    rate_count_ = 0;
    measured_rate_hz_ = 0.0;
    emit connectionChanged(true);
    return true;
}

void RigSession::finishTare(bool ok, const TareOffsets& tare, const QString& message)
{
    taring_ = false;
    if (ok)
        tare_ = tare;
    QString error;
    const std::optional<TailWaveform> next = std::exchange(after_tare_, std::nullopt);
    if (!(ok && next && rig_ && rig_->setWaveform(*next, &error)))
        flapping_ = false;
    emit flappingChanged(flapping_);
    emit tareFinished(ok, ok ? error : message);
}

void RigSession::stopAcquisition()
{
    if (!thread_)
        return;
    thread_->requestStop();
    thread_->wait();
    thread_.reset();
    // The batches the thread queued before it stopped still belong to the history and recording.
    QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
}

void RigSession::disconnectRig()
{
    if (!rig_)
        return;
    rig_->centre();
    stopAcquisition();
    if (recorder_.isOpen()) {
        // The recording ends with its rig; every sample read is in the file.
        QString ignored;
        recorder_.stop(notes_, &ignored);
        emit recordingChanged(false);
    }
    rig_->close();  // stops a tow too
    rig_.reset();
    endTow();
    taring_ = false;
    after_tare_.reset();
    experiment_running_ = false;  // the thread has ended any job (and said so, or never started it)
    health_ = StreamHealth{};
    in_outage_ = false;
    if (flapping_) {
        flapping_ = false;
        emit flappingChanged(false);
    }
    emit connectionChanged(false);
}

bool RigSession::tow(const TowCommand& tow, QString* error)
{
    if (!rig_ || !rig_->canTow()) {
        *error = rig_ ? QStringLiteral("this rig cannot tow: the hardware rig tows with a UR5 (ur5:HOST)")
                      : QStringLiteral("no rig is connected");
        return false;
    }
    if (experiment_running_) {
        *error = QStringLiteral("an experiment is running: abort it first");
        return false;
    }
    if (taring_) {
        *error = QStringLiteral("the rig is taring: tow once the tare is done");
        return false;
    }
    if (in_outage_) {
        *error = QStringLiteral("the rig has lost a device: it is not towed until the device is back");
        return false;
    }
    if (!rig_->tow(tow, error))
        return false;
    tow_ = tow;
    tow_end_t_s_ = last_t_s_ + tow.duration_s;
    if (!towing_) {
        towing_ = true;
        emit towingChanged(true);
    }
    return true;
}

void RigSession::stopTow()
{
    if (rig_ && towing_)
        rig_->stopTow();
    endTow();
}

void RigSession::endTow()
{
    if (!towing_)
        return;
    towing_ = false;
    emit towingChanged(false);
}

QString RigSession::rigDescription() const { return rig_ ? rig_->description() : QString(); }
QJsonObject RigSession::rigMetadata() const { return rig_ ? rig_->metadata() : QJsonObject(); }
RigLimits RigSession::limits() const { return rig_ ? rig_->limits() : RigLimits{}; }

bool RigSession::setWaveform(const TailWaveform& w, QString* error)
{
    if (!rig_) {
        *error = QStringLiteral("no rig is connected");
        return false;
    }
    if (experiment_running_) {
        *error = QStringLiteral("an experiment is running: abort it first");
        return false;
    }
    if (in_outage_ && w.a_deg > 0.0) {
        *error = QStringLiteral("the rig has lost a device: the tail stays centred until it is back");
        return false;
    }
    // Checked here as well as in the rig: a command outside the limits never leaves the session.
    const QString why = rig_->limits().check(w);
    if (!why.isEmpty()) {
        *error = why;
        return false;
    }
    if (taring_) {
        after_tare_ = w;
    } else if (!rig_->setWaveform(w, error)) {
        return false;
    }
    waveform_ = w;
    flapping_ = w.a_deg > 0.0;
    emit flappingChanged(flapping_);
    return true;
}

void RigSession::noteOutage(bool lost, const QString& message, const StreamHealth& health)
{
    health_ = health;
    in_outage_ = lost;
    // The rig stopped the tail when it noticed, and it stays centred when samples return, also
    // after a tare the outage interrupted (which would otherwise flap again once it is done).
    after_tare_.reset();
    if (flapping_) {
        flapping_ = false;
        emit flappingChanged(false);
    }
    if (lost)
        stopTow();  // nothing measures the fish while the device is out
    emit healthUpdated();
    emit outageChanged(lost, message);
}

void RigSession::stop()
{
    abortExperiment();
    after_tare_.reset();
    stopTow();
    if (rig_)
        rig_->centre();
    const bool was = flapping_;
    flapping_ = false;
    if (was)
        emit flappingChanged(false);
}

void RigSession::tare(double seconds)
{
    if (!thread_ || seconds <= 0.0 || experiment_running_)
        return;
    stopTow();  // the zero is the fish at rest
    taring_ = true;
    if (flapping_)
        after_tare_ = waveform_;  // the tare stops the tail; it flaps again afterwards
    thread_->requestTare(seconds);
}

bool RigSession::startExperiment(ExperimentJob job, QString* error)
{
    if (!thread_) {
        *error = QStringLiteral("no rig is connected");
        return false;
    }
    if (taring_) {
        *error = QStringLiteral("the rig is taring: wait for it to finish");
        return false;
    }
    if (experiment_running_) {
        *error = QStringLiteral("an experiment is already running");
        return false;
    }
    if (in_outage_) {
        *error = QStringLiteral("the rig has lost a device: wait for it to come back");
        return false;
    }
    stopTow();  // an experiment tares with the fish at rest, and the tank is too short for it
    QPointer<RigSession> self(this);
    auto done = [self](bool ok, QString message) {
        QMetaObject::invokeMethod(self, [self, ok, message] {
            if (!self) return;
            self->experiment_running_ = false;
            emit self->experimentFinished(ok, message);
        }, Qt::QueuedConnection);
    };
    if (!thread_->requestJob(std::move(job), std::move(done))) {
        *error = QStringLiteral("an experiment is already running");
        return false;
    }
    after_tare_.reset();
    experiment_running_ = true;
    if (flapping_) {  // the experiment commands the tail from here; it is centred at the end
        flapping_ = false;
        emit flappingChanged(false);
    }
    return true;
}

void RigSession::abortExperiment()
{
    if (thread_ && experiment_running_)
        thread_->requestJobStop();
}

void RigSession::setSimSpeed(double speed)
{
    if (thread_)
        thread_->requestSimSpeed(speed);
}

void RigSession::clearHistory()
{
    history_.clear();
    emit historyReset();
}

void RigSession::takeBatch(std::vector<ProcessedSample> batch, const StreamHealth& health)
{
    health_ = health;
    for (const ProcessedSample& s : batch)
        history_.appendSample(s);
    if (!batch.empty())
        last_t_s_ = batch.back().raw.t_s;
    if (towing_ && last_t_s_ >= tow_end_t_s_)
        endTow();  // the rig has ended it by itself
    if (recorder_.isOpen()) {
        QString error;
        for (const ProcessedSample& s : batch)
            if (!recorder_.write(s, &error)) {
                QString ignored;
                recorder_.stop({}, &ignored);
                stop();
                emit recordingChanged(false);
                emit failed(error);
                break;
            }
    }
    rate_count_ += batch.size();
    if (rate_window_.elapsed() >= 1000) {
        measured_rate_hz_ = rate_count_ * 1000.0 / rate_window_.restart();
        rate_count_ = 0;
    }
    emit samplesAdded(static_cast<qsizetype>(batch.size()));
    emit healthUpdated();
}

bool RigSession::startRecording(const QString& base_dir, const QString& notes, const QJsonObject& parameters,
                                QString* error)
{
    if (!rig_) {
        *error = QStringLiteral("connect a rig before recording");
        return false;
    }
    SampleCsvHeader header;
    header.rig = rig_->metadata();
    header.mapping = mapping_;
    header.tare = tare_;
    header.parameters = parameters;
    if (!recorder_.start(base_dir, header, notes, error))
        return false;
    notes_ = notes;
    since_record_.start();
    emit recordingChanged(true);
    return true;
}

bool RigSession::stopRecording(const QString& notes, QString* error, quint64* rows)
{
    if (!recorder_.isOpen())
        return true;
    // Samples already read belong to the recording: take what the thread has queued.
    QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
    if (rows)
        *rows = recorder_.rows();
    const bool ok = recorder_.stop(notes, error);
    emit recordingChanged(false);
    return ok;
}

double RigSession::elapsedSeconds() const
{
    if (recorder_.isOpen())
        return since_record_.elapsed() / 1000.0;
    return rig_ ? since_connect_.elapsed() / 1000.0 : 0.0;
}

bool RigSession::openReplay(const QString& csv_path, QString* error)
{
    CsvTable table;
    if (!CsvTable::read(csv_path, &table, error))
        return false;
    if (table.column(QStringLiteral("t_s")) < 0) {
        *error = QStringLiteral("%1: no t_s column").arg(csv_path);
        return false;
    }
    disconnectRig();
    // A recording keeps its own columns; the plots find theirs by name.
    history_ = PlotHistory::fromTable(table);
    replay_path_ = csv_path;
    emit historyReset();
    emit samplesAdded(static_cast<qsizetype>(history_.rows()));
    return true;
}

}  // namespace finlab
