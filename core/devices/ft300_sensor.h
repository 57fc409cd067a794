#pragma once
// The Robotiq FT300 on its serial port: Modbus RTU (libmodbus) for its identity and to start the
// stream, then 100 Hz frames read raw from the same descriptor by a reader thread.
//
// The reader thread owns the port once the stream runs: it parses frames, times them into 10 ms
// slots, queues them for take(), reports a sensor that falls silent (no good frame for
// lost_after_ms) and retries the connection every retry_every_ms until the sensor answers
// again, so a pulled and re-plugged cable needs no restart. A sensor found streaming at connect
// (a previous program died) is stopped first. stop() ends the stream with the 0xFF jam.
#include <QString>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "devices/ft300_frame_parser.h"
#include "devices/stream_clock.h"
#include "rig/rig.h"

typedef struct _modbus modbus_t;

namespace finlab {

struct Ft300Info {
    QString firmware;  // e.g. "FTS-3.0.2"
    QString serial;    // e.g. "FTS-0042"; empty when the sensor does not know it
    int production_year = 0;
};

struct Ft300Frame {
    RawWrench raw{};
    double arrival_s = 0.0;  // monotonic clock when the bytes were read
    std::uint64_t slot = 0;  // 10 ms slot since the stream started (gaps skip slots)
};

struct Ft300Config {
    QString port;
    int response_timeout_ms = 300;  // one Modbus request
    int lost_after_ms = 200;        // no good frame for this long: the sensor is lost
    int stall_after_ms = 50;        // a longer pause than this (but short of a loss), then frames again: a stall
    int retry_every_ms = 500;       // reconnection attempts while lost
    QString sysfs_root = QStringLiteral("/sys/bus/usb-serial/devices");
};

class Ft300Sensor {
public:
    explicit Ft300Sensor(Ft300Config config);
    ~Ft300Sensor();
    Ft300Sensor(const Ft300Sensor&) = delete;
    Ft300Sensor& operator=(const Ft300Sensor&) = delete;

    // Connects, stops a stream left running, reads the identity and leaves the sensor in Modbus
    // mode. False with *error when nothing answers.
    bool probe(Ft300Info* info, QString* error);
    // Connects, reads the identity, starts the stream and the reader thread.
    bool start(QString* error);
    // Stops the reader, stops the stream (0xFF jam) and closes the port. Safe to call twice.
    void stop();

    // Moves the queued frames to `out`, waiting up to timeout_ms for at least one. False with
    // *error on a timeout, or once after the sensor was lost (it keeps reconnecting).
    bool take(std::vector<Ft300Frame>& out, int timeout_ms, QString* error);

    StreamHealth health() const;
    Ft300Info info() const;
    const Ft300Config& config() const { return config_; }
    std::uint64_t reconnects() const { return reconnects_.load(); }

private:
    bool connectAndIdentify(Ft300Info* info, QString* error);
    bool startStream(QString* error);
    bool stopStream();  // the jam, then silence; true when the line fell silent
    void closePort();
    void readerLoop();
    void markLost(const QString& why);
    double now() const;

    Ft300Config config_;
    QString latency_warning_;
    int latency_ms_ = -1;
    modbus_t* ctx_ = nullptr;
    int fd_ = -1;
    bool streaming_ = false;  // reader thread (or the caller before it starts)

    std::thread reader_;
    std::atomic<bool> quit_{false};
    std::atomic<std::uint64_t> reconnects_{0};

    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::condition_variable wake_;  // lets stop() interrupt the retry wait
    std::deque<Ft300Frame> queue_;
    QString lost_message_;          // pending report for take()
    bool connected_ = false;
    bool lost_ = false;  // fell silent or failed while streaming; cleared on reconnection
    Ft300Info info_;
    Ft300FrameParser parser_;       // reader thread; counters copied under the mutex
    Ft300ParserCounters counters_;
    StreamClock clock_;
    std::uint64_t gaps_ = 0;
    std::uint64_t stalls_ = 0;
    std::uint64_t losses_ = 0;
    double rate_ = 0.0;
};

// "%c%c%c-%u.%u.%u" from registers 500..502, as Robotiq's driver prints it.
QString ft300FirmwareString(const std::uint16_t regs[3]);
// Three characters (510 hi, 510 lo, 511 hi), '-', then (513 << 16 | 512) with at least 4 digits;
// empty when the number is 0 (unknown).
QString ft300SerialString(const std::uint16_t regs[4]);
// Whether firmware registers 500..502 are an FT300's: the id starts with 'F'.
bool ft300FirmwareIdMatches(const std::uint16_t fw[3]);
// The identity from the two Modbus replies: firmware registers 500..502 and serial/year registers
// 510..514. False (and *info untouched) when the firmware id is not an FT300's.
bool ft300InfoFromRegisters(const std::uint16_t fw[3], const std::uint16_t serial[5], Ft300Info* info);

}  // namespace finlab
