#include "fake_ft300.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <modbus/modbus.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include "devices/ft300_frame_parser.h"

namespace finlab::testing {

namespace {
double monotonicNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

bool readable(int fd, int timeout_ms)
{
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
}

constexpr int kRegStart = 180;
constexpr int kRegCount = 515 - kRegStart;
}  // namespace

FakeFt300::FakeFt300(FakeFt300Options options) : options_(std::move(options)) {}

FakeFt300::~FakeFt300()
{
    quit_ = true;
    if (thread_.joinable())
        thread_.join();
    if (map_)
        modbus_mapping_free(map_);
    if (ctx_)
        modbus_free(ctx_);  // not modbus_close: the descriptors are ours, not libmodbus's
    if (master_ >= 0)
        ::close(master_);
    if (slave_ >= 0)
        ::close(slave_);
}

RawWrench FakeFt300::frameValues(std::uint64_t k)
{
    RawWrench r;
    for (int i = 0; i < 6; ++i)
        r[i] = static_cast<std::int16_t>(static_cast<std::int64_t>((k * 7919 + i * 4099) % 60001) - 30000);
    return r;
}

bool FakeFt300::open(QString* error)
{
    char name[128] = {};
    termios tio{};
    cfmakeraw(&tio);
    if (::openpty(&master_, &slave_, name, &tio, nullptr) != 0) {
        *error = QStringLiteral("openpty: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    slave_path_ = QString::fromLocal8Bit(name);
    // The slave stays open here too, so the pty survives the driver closing and reopening it.
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    ctx_ = modbus_new_rtu(name, 19200, 'N', 8, 1);
    map_ = modbus_mapping_new_start_address(0, 0, 0, 0, kRegStart, kRegCount, 0, 0);
    if (!ctx_ || !map_) {
        *error = QStringLiteral("libmodbus: %1").arg(QString::fromLocal8Bit(modbus_strerror(errno)));
        return false;
    }
    modbus_set_slave(ctx_, 9);
    modbus_set_socket(ctx_, master_);  // the server side talks on the master end
    auto reg = [&](int address) -> std::uint16_t& { return map_->tab_registers[address - kRegStart]; };
    for (int i = 0; i < 3; ++i)
        reg(500 + i) = options_.firmware[i];
    for (int i = 0; i < 4; ++i)
        reg(510 + i) = options_.serial[i];
    reg(514) = options_.year;
    const RawWrench first = frameValues(0);
    for (int i = 0; i < 6; ++i)
        reg(180 + i) = static_cast<std::uint16_t>(first[i]);
    streaming_ = options_.start_streaming;
    next_due_s_ = monotonicNow();
    thread_ = std::thread([this] { run(); });
    return true;
}

void FakeFt300::vanish() { vanished_ = true; }

void FakeFt300::reappear()
{
    streaming_ = false;
    reappeared_ = true;
    vanished_ = false;
}

std::vector<RawWrench> FakeFt300::goodFrames() const
{
    std::lock_guard lock(mutex_);
    return good_;
}

std::uint64_t FakeFt300::goodFrameCount() const
{
    std::lock_guard lock(mutex_);
    return good_.size();
}

QByteArray FakeFt300::streamBytes() const
{
    std::lock_guard lock(mutex_);
    return bytes_;
}

void FakeFt300::run()
{
    char buf[256];
    while (!quit_) {
        if (vanished_) {
            if (readable(master_, 5))
                (void)!::read(master_, buf, sizeof buf);  // requests into the void
            continue;
        }
        if (reappeared_.exchange(false))
            while (::read(master_, buf, sizeof buf) > 0) {
            }
        if (streaming_)
            streamStep();
        else
            serveModbus();
    }
}

void FakeFt300::serveModbus()
{
    if (!readable(master_, 10))
        return;
    std::uint8_t req[MODBUS_RTU_MAX_ADU_LENGTH];
    const int n = modbus_receive(ctx_, req);
    if (n <= 0) {
        if (n < 0)
            modbus_flush(ctx_);
        return;
    }
    modbus_reply(ctx_, req, n, map_);
    // Function 16 writing 0x0200 to register 410: the stream starts after the reply.
    const bool start = req[1] == 0x10 && ((req[2] << 8) | req[3]) == 410 && ((req[7] << 8) | req[8]) == 0x0200;
    if (start) {
        ++starts_;
        streaming_ = true;
        next_due_s_ = monotonicNow() + 0.01;
    }
}

bool FakeFt300::jamSeen()
{
    std::uint8_t buf[256];
    int ff = 0;
    for (;;) {
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n <= 0)
            break;
        for (ssize_t i = 0; i < n; ++i)
            ff += buf[i] == 0xFF;
    }
    return ff > 0;
}

void FakeFt300::send(const QByteArray& bytes, bool good, const RawWrench& raw)
{
    // Written under the lock: whoever has read these bytes finds them in the record.
    std::lock_guard lock(mutex_);
    const ssize_t n = ::write(master_, bytes.constData(), static_cast<std::size_t>(bytes.size()));
    if (n > 0)
        bytes_.append(bytes.constData(), n);
    if (good && n == bytes.size())
        good_.push_back(raw);
}

void FakeFt300::streamStep()
{
    // Wait for the next 10 ms slot, watching the line for the host's 0xFF jam.
    for (;;) {
        if (quit_ || vanished_)
            return;
        if (jamSeen()) {
            ++jams_;
            streaming_ = false;
            // Swallow the rest of the jam, then listen for Modbus again.
            double quiet_since = monotonicNow();
            while (!quit_ && monotonicNow() - quiet_since < 0.04) {
                if (readable(master_, 5) && jamSeen())
                    quiet_since = monotonicNow();
            }
            return;
        }
        const double wait = next_due_s_ - monotonicNow();
        if (wait <= 0)
            break;
        readable(master_, std::max(1, static_cast<int>(wait * 1000)));
    }
    next_due_s_ += 0.01;

    const std::uint64_t k = goodFrameCount();
    if (k >= options_.vanish_after) {
        vanished_ = true;
        return;
    }
    if (k >= options_.frame_limit)
        return;
    if (options_.fault_every > 0 && k > 0 && k % options_.fault_every == 0 && k != faulted_at_ &&
        !options_.faults.empty()) {
        faulted_at_ = k;  // once per frame: a DropBytes leaves k where it was
        const StreamFault fault = options_.faults[next_fault_++ % options_.faults.size()];
        ++faults_sent_;
        switch (fault) {
        case StreamFault::CorruptCrc: {
            auto bad = encodeFt300Frame(frameValues(k + 1000000));
            bad[15] ^= 0x5A;
            send(QByteArray(reinterpret_cast<const char*>(bad.data()), 16), false);
            break;
        }
        case StreamFault::Garbage:
            send(QByteArray::fromHex("00 13 20 4E 07 20 4E 20 99"), false);
            break;
        case StreamFault::Split:
            split_next_ = true;
            break;
        case StreamFault::HeaderInPayload:
            payload_header_next_ = true;
            break;
        case StreamFault::Stall:
            // The schedule runs on: after the pause the overdue slots are sent back to back, as
            // a USB adapter releases what it held.
            ::usleep(static_cast<useconds_t>(options_.stall_ms) * 1000);
            break;
        case StreamFault::DropBytes: {
            const auto f = encodeFt300Frame(frameValues(k));
            QByteArray torn(reinterpret_cast<const char*>(f.data()), 16);
            torn.remove(6, 3);
            send(torn, false);
            return;  // this slot's frame is gone; the next slot carries the next good frame
        }
        }
    }
    RawWrench raw = frameValues(k);
    if (payload_header_next_) {
        raw[0] = 0x4E20;  // Fx = 200.00 N: the bytes 20 4E inside the payload
        raw[3] = 0x4E20;  // Mx = 20.000 N*m
        payload_header_next_ = false;
    }
    const auto f = encodeFt300Frame(raw);
    const QByteArray frame(reinterpret_cast<const char*>(f.data()), 16);
    if (!split_next_) {
        send(frame, true, raw);
        return;
    }
    split_next_ = false;
    send(frame.left(1), false);
    ::usleep(2000);
    send(frame.mid(1, 6), false);
    ::usleep(2000);
    {
        std::lock_guard lock(mutex_);
        const ssize_t n = ::write(master_, frame.constData() + 7, 9);
        if (n > 0)
            bytes_.append(frame.constData() + 7, n);
        if (n == 9)
            good_.push_back(raw);
    }
}

}  // namespace finlab::testing
