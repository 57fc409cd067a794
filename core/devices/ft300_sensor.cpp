#include "devices/ft300_sensor.h"

#include <QElapsedTimer>
#include <QFile>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <modbus/modbus.h>
#include <unistd.h>

#include "devices/serial_port.h"

namespace finlab {

namespace {
constexpr int kSlaveId = 9;
constexpr int kBaud = 19200;
constexpr int kStreamRegister = 410;
constexpr std::uint16_t kStreamStart = 0x0200;
constexpr int kFirmwareRegister = 500;
constexpr int kSerialRegister = 510;
constexpr int kYearRegister = 514;
constexpr int kListenForStreamMs = 60;  // a streaming sensor sends a frame every 10 ms
constexpr int kJamMs = 500;             // 0xFF for about 0.5 s stops the stream
constexpr int kSilenceMs = 80;
constexpr int kSilenceCapMs = 1000;
constexpr int kSettleMs = 100;          // before the next Modbus request

QString modbusError() { return QString::fromLocal8Bit(modbus_strerror(errno)); }

std::chrono::steady_clock::time_point steadyNow() { return std::chrono::steady_clock::now(); }

// Reads and drops whatever arrives until the line has been silent for silence_ms (true) or
// cap_ms has passed (false).
bool drainUntilSilent(int fd, int silence_ms, int cap_ms)
{
    QElapsedTimer total, quiet;
    total.start();
    quiet.start();
    char buf[256];
    while (total.elapsed() < cap_ms) {
        const int r = waitReadable(fd, 10);
        if (r < 0)
            return false;
        if (r > 0) {
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n > 0) {
                quiet.restart();
                continue;
            }
            if (n == 0 || (errno != EAGAIN && errno != EINTR))
                return false;
        }
        if (quiet.elapsed() >= silence_ms)
            return true;
    }
    return false;
}
}  // namespace

// Built piece by piece, not with chained QString::arg(): a register byte that is '%' followed by
// a digit would become a place marker for the next arg() and garble the rest.
QString ft300FirmwareString(const std::uint16_t r[3])
{
    QString s;
    s += QChar(r[0] >> 8);
    s += QChar(r[0] & 0xFF);
    s += QChar(r[1] >> 8);
    s += QLatin1Char('-');
    s += QString::number(r[1] & 0xFF) + QLatin1Char('.') + QString::number(r[2] >> 8) + QLatin1Char('.')
        + QString::number(r[2] & 0xFF);
    return s;
}

QString ft300SerialString(const std::uint16_t r[4])
{
    const quint32 number = (static_cast<quint32>(r[3]) << 16) | r[2];
    if (number == 0)
        return {};
    QString s;
    s += QChar(r[0] >> 8);
    s += QChar(r[0] & 0xFF);
    s += QChar(r[1] >> 8);
    s += QLatin1Char('-');
    s += QStringLiteral("%1").arg(number, 4, 10, QLatin1Char('0'));
    return s;
}

bool ft300FirmwareIdMatches(const std::uint16_t fw[3]) { return (fw[0] >> 8) == 'F'; }

bool ft300InfoFromRegisters(const std::uint16_t fw[3], const std::uint16_t serial[5], Ft300Info* info)
{
    if (!ft300FirmwareIdMatches(fw))
        return false;
    info->firmware = ft300FirmwareString(fw);
    info->serial = ft300SerialString(serial);
    info->production_year = serial[4];
    return true;
}

Ft300Sensor::Ft300Sensor(Ft300Config config) : config_(std::move(config))
{
    latency_warning_ = usbLatencyWarning(config_.port, &latency_ms_, config_.sysfs_root);
    // The adapter delivers bytes in bursts up to its latency timer late: no gap within that.
    clock_.setTolerance(0.005 + (latency_ms_ > 0 ? latency_ms_ : 2) * 1e-3);
}

Ft300Sensor::~Ft300Sensor() { stop(); }

double Ft300Sensor::now() const
{
    return std::chrono::duration<double>(steadyNow().time_since_epoch()).count();
}

void Ft300Sensor::closePort()
{
    if (ctx_) {
        modbus_close(ctx_);
        modbus_free(ctx_);
    }
    ctx_ = nullptr;
    fd_ = -1;
    streaming_ = false;
}

bool Ft300Sensor::connectAndIdentify(Ft300Info* info, QString* error)
{
    closePort();
    ctx_ = modbus_new_rtu(QFile::encodeName(config_.port).constData(), kBaud, 'N', 8, 1);
    if (!ctx_) {
        if (error) *error = QStringLiteral("FT300: cannot use %1: %2").arg(config_.port, modbusError());
        return false;
    }
    modbus_set_slave(ctx_, kSlaveId);
    const int to = config_.response_timeout_ms;
    modbus_set_response_timeout(ctx_, to / 1000, (to % 1000) * 1000);
    // No modbus_rtu_set_serial_mode: it is an RS-485 ioctl that FTDI adapters and ptys refuse.
    if (modbus_connect(ctx_) != 0) {
        if (error) *error = QStringLiteral("FT300: cannot open %1: %2").arg(config_.port, modbusError());
        closePort();
        return false;
    }
    fd_ = modbus_get_socket(ctx_);

    // Any byte before a request means a stream left running: stop it first.
    char buf[64];
    bool heard = false;
    QElapsedTimer listen;
    listen.start();
    while (!heard && listen.elapsed() < kListenForStreamMs) {
        if (waitReadable(fd_, kListenForStreamMs) > 0 && ::read(fd_, buf, sizeof buf) > 0)
            heard = true;
    }
    if (heard && !stopStream()) {
        if (error) *error = QStringLiteral("FT300 on %1 keeps sending after the stop request (0xFF jam)").arg(config_.port);
        closePort();
        return false;
    }
    modbus_flush(ctx_);

    std::uint16_t fw[3] = {}, serial[5] = {};
    if (modbus_read_registers(ctx_, kFirmwareRegister, 3, fw) != 3) {
        if (error)
            *error = QStringLiteral("no FT300 answers on %1 (Modbus id %2, %3 8N1): %4")
                         .arg(config_.port).arg(kSlaveId).arg(kBaud).arg(modbusError());
        closePort();
        return false;
    }
    if (!ft300FirmwareIdMatches(fw)) {
        if (error)
            *error = QStringLiteral("the device on %1 is not an FT300 (firmware id %2)").arg(config_.port, ft300FirmwareString(fw));
        closePort();
        return false;
    }
    if (modbus_read_registers(ctx_, kSerialRegister, 5, serial) != 5) {
        if (error) *error = QStringLiteral("FT300 on %1: reading its serial number failed: %2").arg(config_.port, modbusError());
        closePort();
        return false;
    }
    static_assert(kYearRegister == kSerialRegister + 4);
    return ft300InfoFromRegisters(fw, serial, info);
}

bool Ft300Sensor::startStream(QString* error)
{
    const std::uint16_t start = kStreamStart;
    // Function 16: the sensor ignores function 06 (modbus_write_register) for this register.
    if (modbus_write_registers(ctx_, kStreamRegister, 1, &start) != 1) {
        if (error) *error = QStringLiteral("FT300 on %1 did not start its stream: %2").arg(config_.port, modbusError());
        closePort();
        return false;
    }
    streaming_ = true;
    return true;
}

bool Ft300Sensor::stopStream()
{
    if (fd_ < 0)
        return false;
    const char ff = static_cast<char>(0xFF);
    QElapsedTimer jam;
    jam.start();
    char buf[256];
    // About one byte per 10 ms: the sensor needs the line jammed for a while, not a burst.
    for (int sent = 0; jam.elapsed() < kJamMs;) {
        if (sent * 10 <= jam.elapsed()) {
            if (!writeAll(fd_, &ff, 1, 100))
                return false;
            ++sent;
        }
        if (waitReadable(fd_, 5) > 0)
            (void)!::read(fd_, buf, sizeof buf);  // the stream's last frames: dropped
    }
    const bool silent = drainUntilSilent(fd_, kSilenceMs, kSilenceCapMs);
    ::usleep(kSettleMs * 1000);
    streaming_ = false;
    return silent;
}

bool Ft300Sensor::probe(Ft300Info* info, QString* error)
{
    if (reader_.joinable()) {
        *info = this->info();
        return true;
    }
    const bool ok = connectAndIdentify(info, error);
    closePort();
    return ok;
}

bool Ft300Sensor::start(QString* error)
{
    if (reader_.joinable())
        return true;
    Ft300Info info;
    if (!connectAndIdentify(&info, error) || !startStream(error))
        return false;
    {
        std::lock_guard lock(mutex_);
        info_ = info;
        connected_ = true;
        lost_ = false;
        queue_.clear();
        lost_message_.clear();
    }
    quit_ = false;
    reader_ = std::thread([this] { readerLoop(); });
    return true;
}

void Ft300Sensor::stop()
{
    if (reader_.joinable()) {
        {
            std::lock_guard lock(mutex_);
            quit_ = true;
        }
        wake_.notify_all();
        reader_.join();
    }
    if (streaming_)
        stopStream();
    closePort();
    std::lock_guard lock(mutex_);
    connected_ = false;
}

void Ft300Sensor::markLost(const QString& why)
{
    closePort();
    parser_.reset();
    std::lock_guard lock(mutex_);
    connected_ = false;
    lost_ = true;
    ++losses_;
    lost_message_ = QStringLiteral("FT300 on %1 lost: %2; reconnecting").arg(config_.port, why);
    ready_.notify_all();
}

void Ft300Sensor::readerLoop()
{
    std::vector<std::uint8_t> buf(512);
    std::vector<RawWrench> frames;
    double last_good = now();
    bool had_frame = false;  // since the stream (re)started: the wait for the first frame is no stall
    auto next_retry = steadyNow();
    while (!quit_) {
        if (fd_ < 0) {
            {
                std::unique_lock lock(mutex_);
                wake_.wait_until(lock, next_retry, [this] { return quit_.load(); });
            }
            if (quit_)
                break;
            next_retry = steadyNow() + std::chrono::milliseconds(config_.retry_every_ms);
            Ft300Info info;
            if (connectAndIdentify(&info, nullptr) && startStream(nullptr)) {
                parser_.reset();
                last_good = now();
                had_frame = false;
                ++reconnects_;
                std::lock_guard lock(mutex_);
                info_ = info;
                connected_ = true;
                lost_ = false;
                clock_.restart();
            }
            continue;
        }
        const int r = waitReadable(fd_, 20);
        if (r < 0) {
            markLost(QStringLiteral("the port reports an error"));
            continue;
        }
        if (r > 0) {
            const ssize_t n = ::read(fd_, buf.data(), buf.size());
            if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
                markLost(n == 0 ? QStringLiteral("the port was closed") : QString::fromLocal8Bit(std::strerror(errno)));
                continue;
            }
            if (n > 0) {
                const double arrival = now();
                frames.clear();
                parser_.feed(buf.data(), static_cast<std::size_t>(n), frames);
                std::lock_guard lock(mutex_);
                std::uint64_t slot = clock_.onFrames(arrival, frames.size());
                for (const RawWrench& raw : frames)
                    queue_.push_back({raw, arrival, slot++});
                counters_ = parser_.counters();
                gaps_ = clock_.gaps();
                rate_ = clock_.framesPerSecond();
                if (!frames.empty()) {
                    // Five periods without a frame is no jitter; the sensor was not lost either
                    // (that would have been noticed below), so the stream stalled and resumed.
                    if (had_frame && (arrival - last_good) * 1000.0 > config_.stall_after_ms)
                        ++stalls_;
                    had_frame = true;
                    last_good = arrival;
                    ready_.notify_all();
                }
            }
        }
        if ((now() - last_good) * 1000.0 > config_.lost_after_ms)
            markLost(QStringLiteral("no frame for %1 ms").arg(config_.lost_after_ms));
    }
}

bool Ft300Sensor::take(std::vector<Ft300Frame>& out, int timeout_ms, QString* error)
{
    std::unique_lock lock(mutex_);
    const bool woke = ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                                      [this] { return !queue_.empty() || !lost_message_.isEmpty(); });
    if (!queue_.empty()) {
        out.insert(out.end(), queue_.begin(), queue_.end());
        queue_.clear();
        return true;
    }
    if (!lost_message_.isEmpty()) {
        if (error) *error = lost_message_;
        lost_message_.clear();
        return false;
    }
    (void)woke;
    if (error)
        *error = QStringLiteral("FT300 on %1: no frame in %2 ms%3")
                     .arg(config_.port).arg(timeout_ms)
                     .arg(connected_ ? QString() : QStringLiteral(" (not connected; retrying)"));
    return false;
}

StreamHealth Ft300Sensor::health() const
{
    std::lock_guard lock(mutex_);
    StreamHealth h;
    h.frames = counters_.frames;
    h.crc_errors = counters_.crc_errors;
    h.resyncs = counters_.resyncs;
    h.gaps = gaps_;
    h.stalls = stalls_;
    h.frames_per_s = rate_;
    h.connected = connected_;
    h.sensor_losses = losses_;
    h.sensor_out_s = static_cast<double>(clock_.outageSlots()) * clock_.period();
    h.warning = lost_ ? QStringLiteral("FT300 on %1 lost; reconnecting").arg(config_.port) : latency_warning_;
    return h;
}

Ft300Info Ft300Sensor::info() const
{
    std::lock_guard lock(mutex_);
    return info_;
}

}  // namespace finlab
