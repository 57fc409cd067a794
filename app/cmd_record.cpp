// finlab record: hold the tail still for the tare, flap it, write every sample to a CSV.
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonObject>
#include <array>
#include <cmath>

#include "command_line.h"
#include "command_rig.h"
#include "commands.h"
#include "io/sample_csv.h"
#include "output_claim.h"

namespace finlab::cli {

namespace {

// Mean of the mapped forces over the whole cycles of the recording (the incomplete cycles at
// both ends are left out, as the cycle averager would). Streaming: the cycles before the current
// one are summed up, the current one is held apart until the next begins, so a recording of any
// length keeps two running means, not its samples. After an outage the cycle it cut is left out
// too (interrupt()).
class WholeCycleMean final : public SampleConsumer {
public:
    void consume(const ProcessedSample& s) override
    {
        const double cycle = std::floor(s.raw.phase_cycles);
        if (!started_) {
            started_ = true;
            first_ = std::ceil(s.raw.phase_cycles);
            current_ = cycle;
        }
        if (cycle != current_) {
            if (current_ >= first_) {
                forward_.add(pending_forward_);
                lateral_.add(pending_lateral_);
                ++cycles_;
            }
            pending_forward_ = pending_lateral_ = Sum{};
            current_ = cycle;
        }
        pending_forward_.add(s.forward_N);
        pending_lateral_.add(s.lateral_N);
    }
    // The samples stopped (an outage): the cycle in progress is incomplete; the next whole one
    // after the samples resume counts again.
    void interrupt()
    {
        started_ = false;
        pending_forward_ = pending_lateral_ = Sum{};
    }
    bool compute(double* forward, double* lateral, long* cycles) const
    {
        // The cycle in progress at the end is incomplete: left out.
        *cycles = cycles_;
        if (*cycles < 1 || forward_.n == 0)
            return false;
        *forward = forward_.mean();
        *lateral = lateral_.mean();
        return true;
    }

private:
    // Plain sums: 10^7 samples of a few newtons lose nothing at the 4 decimals printed.
    struct Sum {
        double sum = 0.0;
        quint64 n = 0;
        void add(double x) { sum += x; ++n; }
        void add(const Sum& o) { sum += o.sum; n += o.n; }
        double mean() const { return sum / static_cast<double>(n); }
    };
    bool started_ = false;
    double first_ = 0.0, current_ = 0.0;
    long cycles_ = 0;
    Sum forward_, lateral_, pending_forward_, pending_lateral_;
};

class CsvRecorder final : public SampleConsumer {
public:
    CsvRecorder(SampleCsvWriter& writer, double rate) : writer_(writer), flush_every_(static_cast<quint64>(rate)) {}
    void consume(const ProcessedSample& s) override
    {
        if (writer_.rows() == 0)
            t0_ = s.raw.t_s;
        ProcessedSample row = s;
        row.raw.t_s = toMicro(s.raw.t_s - t0_);
        writer_.write(row);
        if (writer_.rows() % flush_every_ == 0 && !writer_.flush(&error_))
            failed_ = true;
    }
    bool failed() const { return failed_; }
    const QString& error() const { return error_; }

private:
    SampleCsvWriter& writer_;
    quint64 flush_every_;
    double t0_ = 0.0;
    bool failed_ = false;
    QString error_;
};

// --tow VX[,VY,VZ]: one number is a speed along the fish's heading (x).
bool towOption(const QCommandLineParser& parser, std::array<double, 3>* velocity, QString* message)
{
    const QString text = parser.value("tow");
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() != 1 && parts.size() != 3) {
        *message = QStringLiteral("--tow: give a speed in m/s along the heading (VX) or a velocity VX,VY,VZ, not '%1'").arg(text);
        return false;
    }
    *velocity = {};
    for (int i = 0; i < parts.size(); ++i) {
        bool ok = false;
        const double v = parts[i].trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            *message = QStringLiteral("--tow: '%1' is not a number").arg(parts[i].trimmed());
            return false;
        }
        (*velocity)[i] = v;
    }
    return true;
}

}  // namespace

int runRecord(const QStringList& args)
{
    const QString cmd = "record";
    QCommandLineParser p;
    RigOptions::addTo(p);
    p.addOption({"a", "Amplitude a in deg.", "DEG"});
    p.addOption({"b", "Offset b in deg (default 0).", "DEG"});
    p.addOption({"f", "Frequency f in Hz.", "HZ"});
    p.addOption({"duration", "Recording length in s (after the tare).", "S"});
    p.addOption({"tare", "Seconds of still tail averaged for the tare before flapping (default 2; 0: no tare).", "S"});
    p.addOption({"out", "Output samples CSV.", "FILE.csv"});
    p.addOption({"ride-out", "Ride out a lost sensor or a silent servo link for up to this many seconds: the tail "
                             "stops, and flaps again when samples return; the recording goes on. An outage during "
                             "the tare is waited out the same way and the tare taken again (default 0: the "
                             "recording ends at the first outage, its rows kept).", "S"});
    p.addOption({"tow", "Tow the rig through the tank for the whole recording, to simulate a current: a speed in "
                        "m/s along the fish's heading, or VX,VY,VZ (the UR5's base frame, x the heading). The "
                        "simulated rig tows too. At most 0.25 m/s, and no farther than the tank's 0.3048 m.",
                 "M/S"});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Flap the tail with theta = b + a sin(2 pi f t) and record every sensor sample.\n"
                     "With a hardware sensor and no servo (--rig ft300:PORT), --a/--b/--f may be left out.",
                     &code))
        return code;

    RigOptions rig_options;
    QString message = rig_options.readFrom(p);
    if (!message.isEmpty())
        return fail(cmd, message, kBadInput);

    const bool drives_tail = rig_options.spec.drivesTail();
    TailWaveform w;
    double duration = 0.0, tare_s = 2.0, ride_out_s = 0.0;
    if (!numberOption(p, "a", &w.a_deg, &message) || !numberOption(p, "b", &w.b_deg, &message)
        || !numberOption(p, "f", &w.f_hz, &message) || !numberOption(p, "duration", &duration, &message)
        || !numberOption(p, "tare", &tare_s, &message) || !numberOption(p, "ride-out", &ride_out_s, &message))
        return fail(cmd, message, kBadInput);
    if (ride_out_s < 0.0 || ride_out_s > 86400.0)
        return fail(cmd, "--ride-out: give 0 to 86400 s", kBadInput);
    if (drives_tail && (!p.isSet("a") || !p.isSet("f")))
        return fail(cmd, "--a and --f are required to drive the tail", kBadInput);
    if (!p.isSet("duration") || duration <= 0.0 || duration > kMaxRunSeconds)
        return fail(cmd, QStringLiteral("--duration: give a recording length greater than 0 s and at most %1 s (a week)")
                             .arg(kMaxRunSeconds), kBadInput);
    if (tare_s < 0.0 || tare_s > kMaxTareSeconds)
        return fail(cmd, QStringLiteral("--tare: give 0 to %1 s").arg(kMaxTareSeconds), kBadInput);
    if (!p.isSet("out"))
        return fail(cmd, "--out: give the output CSV file", kBadInput);
    const QString out_path = p.value("out");
    // Samples are never written over: the same --out twice would lose the first recording. An
    // empty file or a device (/dev/null for a soak) holds nothing to lose.
    if (const QFileInfo out_info(out_path); out_info.isFile() && out_info.size() > 0)
        return fail(cmd, QStringLiteral("--out: %1 exists; a recording is never written over: give a new file")
                             .arg(out_path), kBadInput);
    else if (out_info.isDir() || out_info.fileName().isEmpty())
        return fail(cmd, QStringLiteral("--out: %1 is a folder; give the CSV file to write").arg(out_path), kBadInput);
    // A device is accepted (/dev/null), but not the rig's own: the CSV would go down the sensor's
    // or the servo's serial line.
    for (const auto& [device, port] : {std::pair{"the FT300", rig_options.spec.ft300_port},
                                       std::pair{"the servo link", rig_options.spec.servo_port}})
        if (!port.isEmpty() && !sameFileClash({{"--rig", port}, {"--out", out_path}}).isEmpty())
            return fail(cmd, QStringLiteral("--out: %1 is the serial port of %2 (--rig); give the CSV file to write")
                                 .arg(out_path, QLatin1String(device)), kBadInput);
    if (drives_tail) {
        const QString why = rig_options.limits().check(w);
        if (!why.isEmpty())
            return fail(cmd, why, kBadInput);
    }
    const bool towing = p.isSet("tow");
    TowCommand tow;
    tow.duration_s = duration;
    if (towing) {
        if (!towOption(p, &tow.velocity_m_s, &message))
            return fail(cmd, message, kBadInput);
        if (!rig_options.spec.simulated && rig_options.spec.ur5_host.isEmpty())
            return fail(cmd, "--tow: this rig has no UR5 to tow it (--rig ft300:PORT,servo:PORT,ur5:HOST)", kBadInput);
        if (const QString why = rig_options.limits().tow.check(tow); !why.isEmpty())
            return fail(cmd, "--tow: " + why, kBadInput);
        // The tank is too short to carry a tow on over an outage's wait.
        if (ride_out_s > 0.0)
            return fail(cmd, "--tow and --ride-out: a tow cannot wait an outage out; record without one of them", kBadInput);
    }

    // The CSV's folder is made and the file created (empty, claimed) now, as the other commands
    // make their --out folders, and before the rig is opened: a path that cannot be written
    // costs no tare. The header, which holds the tare, is written once the rig is tared.
    if (const QString folder = QFileInfo(out_path).absolutePath(); !QDir().mkpath(folder))
        return fail(cmd, QStringLiteral("--out: cannot create the folder %1").arg(folder), kRuntimeFailure);
    // While this run tares, its claim is an empty file, which a second run with the same --out
    // would accept: the lock beside it (out.csv.lock) is held for the whole recording.
    OutputLock out_lock;
    if (const QString taken = claimOutput(&out_lock, out_path, OutputLock::Kind::File); !taken.isEmpty())
        return fail(cmd, taken, kBadInput);
    const bool created = !QFileInfo::exists(out_path);
    if (created) {
        QFile claim(out_path);
        if (!claim.open(QIODevice::WriteOnly | QIODevice::NewOnly))
            return fail(cmd, QStringLiteral("--out: %1: cannot create: %2").arg(out_path, claim.errorString()),
                        kRuntimeFailure);
    }

    // With --ride-out, an outage during the tare is waited out too, and the tare taken again.
    const OutageHandling tare_outage = tareOutageWait(cmd, static_cast<int>(std::ceil(ride_out_s)));
    CommandRig device(cmd, rig_options);
    if (const int failed = device.open(tare_s, ride_out_s > 0.0 ? &tare_outage : nullptr); failed != kOk) {
        if (created)
            QFile::remove(out_path);  // the empty file claimed above: nothing was recorded
        return failed;
    }
    Rig& rig = device.rig();
    AcquisitionPipeline& pipeline = device.pipeline();
    AcquisitionLoop& loop = device.loop();

    SampleCsvHeader header;
    header.rig = rig.metadata();
    header.mapping = pipeline.mapping();
    header.tare = pipeline.tare();
    header.parameters = {{"a_deg", w.a_deg}, {"b_deg", w.b_deg}, {"f_Hz", w.f_hz}, {"duration_s", duration},
                         {"tare_s", tare_s}, {"rig_spec", rig_options.spec.toString()}};
    if (towing) {
        header.parameters.insert("tow_x_m_s", tow.velocity_m_s[0]);
        header.parameters.insert("tow_y_m_s", tow.velocity_m_s[1]);
        header.parameters.insert("tow_z_m_s", tow.velocity_m_s[2]);
    }
    SampleCsvWriter writer;
    // Refused before the first row (the file, the servo or the UR5 after the tare): nothing was
    // recorded, so the file is left as it was found: one this run created goes, as it does when
    // the tare fails, and an empty one given is emptied of the header again.
    auto abortBeforeTheFirstRow = [&](const QString& why) {
        QString ignored;  // the run fails with `why` either way
        writer.close(&ignored);
        if (created)
            QFile::remove(out_path);
        else if (QFileInfo(out_path).isFile())
            QFile::resize(out_path, 0);
        return device.abort(why + QStringLiteral("; nothing was recorded"));
    };
    if (!writer.open(out_path, header, &message))
        return abortBeforeTheFirstRow(message);

    if (drives_tail && !rig.setWaveform(w, &message))
        return abortBeforeTheFirstRow(message);
    // The tow starts with the flapping, after the tare, and lasts the recording; closing the
    // rig (at the end, on an error, on Ctrl-C) stops it.
    if (towing && !rig.tow(tow, &message))
        return abortBeforeTheFirstRow(message);

    QElapsedTimer wall;
    wall.start();
    CsvRecorder recorder(writer, rig.sampleRateHz());
    WholeCycleMean means;
    loop.addConsumer(&recorder);
    loop.addConsumer(&means);
    if (ride_out_s > 0.0) {
        // The loop reads with a 1 s timeout: one failed read per second of outage.
        OutageHandling outage;
        outage.patience_reads = static_cast<int>(std::ceil(ride_out_s));
        outage.stop = &stopRequested();
        outage.lost = [&](const QString& why) {
            means.interrupt();
            QString ignored;  // a failing disk shows at the next flush or at close
            writer.flush(&ignored);  // the rows so far are on disk for the whole wait
            err() << "finlab record: " << why << "; waiting up to " << ride_out_s << " s for it to return ("
                  << writer.rows() << " samples so far)" << Qt::endl;
        };
        outage.recovered = [&](QString* error) {
            // The loop has restarted the cycle means; the rig has stopped the tail.
            if (drives_tail && !rig.setWaveform(w, error))
                return false;
            err() << "finlab record: samples flow again; recording on" << Qt::endl;
            return true;
        };
        loop.setOutageHandling(std::move(outage));
    }
    const quint64 rows_wanted = static_cast<quint64>(std::llround(duration * rig.sampleRateHz()));
    bool interrupted = false;
    const bool ok = loop.runUntil(
        [&](const ProcessedSample&) {
            interrupted = stopRequested().load();
            return interrupted || recorder.failed() || writer.rows() >= rows_wanted;
        },
        &message);
    rig.close();
    if (!writer.close(&message) || recorder.failed())
        return fail(cmd, recorder.failed() ? recorder.error() : message, kRuntimeFailure);
    if (!ok)
        return fail(cmd, message + QStringLiteral(" (%1 samples kept in %2)").arg(writer.rows()).arg(p.value("out")),
                    kRuntimeFailure);

    out() << "recorded " << writer.rows() << " samples (" << QString::number(writer.rows() / rig.sampleRateHz(), 'g', 6) << " s) to "
          << p.value("out") << " in " << wall.elapsed() << " ms" << Qt::endl;
    if (towing)
        out() << "towed at " << QString::number(tow.speed(), 'g', 6) << " m/s for " << QString::number(duration, 'g', 6)
              << " s (" << QString::number(tow.travel_m(), 'f', 3) << " m)" << Qt::endl;
    double forward = 0, lateral = 0;
    long cycles = 0;
    if (means.compute(&forward, &lateral, &cycles))
        out() << "mean over " << cycles << " whole cycles: forward " << QString::number(forward, 'f', 4) << " N, lateral "
              << QString::number(lateral, 'f', 4) << " N" << Qt::endl;
    else
        out() << "no whole flapping cycle recorded: no cycle mean" << Qt::endl;
    const StreamHealth h = rig.health();
    out() << "stream: " << h.frames << " frames, " << h.crc_errors << " CRC errors, " << h.resyncs << " resyncs, "
          << h.gaps << " gaps, " << h.stalls << " stalls";
    if (h.sensor_losses > 0)
        out() << ", sensor lost " << h.sensor_losses << " time(s) for " << QString::number(h.sensor_out_s, 'f', 2) << " s";
    out() << Qt::endl;
    if (!h.warning.isEmpty())
        err() << "finlab record: warning: " << h.warning << Qt::endl;
    if (interrupted) {
        err() << "finlab record: interrupted; the samples so far are in " << p.value("out") << Qt::endl;
        return kRuntimeFailure;
    }
    return kOk;
}

}  // namespace finlab::cli
