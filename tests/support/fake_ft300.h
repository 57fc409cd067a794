#pragma once
// A simulated Robotiq FT300 on a pseudo-terminal, speaking the real protocol: a libmodbus RTU
// server (slave 9) for the identity registers and the stream start (0x0200 written to 410 with
// function 16), then raw 16-byte frames at 100 Hz until the host jams the line with 0xFF.
// Faults can be injected into the stream; every byte and every good frame it sends is recorded,
// so tests can compare the driver's output with what went over the wire.
#include <QByteArray>
#include <QString>
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "rig/wrench_encoding.h"

typedef struct _modbus modbus_t;
typedef struct _modbus_mapping_t modbus_mapping_t;

namespace finlab::testing {

enum class StreamFault {
    CorruptCrc,       // a whole frame whose CRC does not match (not a good frame)
    Garbage,          // bytes between frames, including a false 20 4E header
    Split,            // the next good frame written in three pieces, a few ms apart
    HeaderInPayload,  // the next good frame carries Fx = 200.00 N and Mx = 20.000 N*m (raw 0x4E20)
    Stall,            // the line falls quiet for stall_ms, then the frames due meanwhile come at once
    DropBytes,        // three bytes of the next frame never arrive: that frame (its slot) is lost
};

struct FakeFt300Options {
    bool start_streaming = false;  // streaming before any request (a previous program died)
    int fault_every = 0;           // a fault before every n-th good frame (0: none)
    int stall_ms = 100;            // length of a Stall (shorter than the driver's 200 ms loss)
    std::vector<StreamFault> faults{StreamFault::CorruptCrc, StreamFault::Garbage, StreamFault::Split,
                                    StreamFault::HeaderInPayload};
    std::uint64_t frame_limit = ~0ull;  // stop sending (stay in stream mode) after this many good frames
    std::uint64_t vanish_after = ~0ull; // vanish (as vanish()) after this many good frames
    std::uint16_t firmware[3] = {('F' << 8) | 'T', ('S' << 8) | 3, (0 << 8) | 2};  // FTS-3.0.2
    std::uint16_t serial[4] = {('F' << 8) | 'T', ('S' << 8), 1234, 0};              // FTS-1234
    std::uint16_t year = 2019;
};

class FakeFt300 {
public:
    explicit FakeFt300(FakeFt300Options options = {});
    ~FakeFt300();

    bool open(QString* error);  // creates the pty and starts the sensor thread
    QString portPath() const { return slave_path_; }

    void vanish();    // falls silent and ignores requests (a pulled cable)
    void reappear();  // answers again, in Modbus mode (re-plugged, powered up)

    bool streaming() const { return streaming_.load(); }
    int jams() const { return jams_.load(); }
    int streamStarts() const { return starts_.load(); }
    std::vector<RawWrench> goodFrames() const;
    std::uint64_t goodFrameCount() const;
    std::uint64_t faultsSent() const { return faults_sent_.load(); }
    QByteArray streamBytes() const;  // every stream byte written, in order

    // The k-th good frame's values (before a HeaderInPayload fault changes Fx and Mx).
    static RawWrench frameValues(std::uint64_t k);

private:
    void run();
    void serveModbus();
    void streamStep();
    bool jamSeen();
    void send(const QByteArray& bytes, bool good, const RawWrench& raw = {});

    FakeFt300Options options_;
    int master_ = -1, slave_ = -1;
    QString slave_path_;
    modbus_t* ctx_ = nullptr;
    modbus_mapping_t* map_ = nullptr;
    std::thread thread_;
    std::atomic<bool> quit_{false}, vanished_{false}, streaming_{false}, reappeared_{false};
    std::atomic<int> jams_{0}, starts_{0};
    std::atomic<std::uint64_t> faults_sent_{0};

    mutable std::mutex mutex_;
    std::vector<RawWrench> good_;
    QByteArray bytes_;
    std::uint64_t k_ = 0;             // next good frame
    std::size_t next_fault_ = 0;
    std::uint64_t faulted_at_ = ~0ull;  // k of the last fault
    bool payload_header_next_ = false;
    bool split_next_ = false;
    double next_due_s_ = 0.0;
};

}  // namespace finlab::testing
