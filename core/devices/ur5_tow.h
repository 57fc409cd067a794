#pragma once
// Tows the rig with a UR5: URScript programs sent to the controller's secondary interface
// (TCP 30002). A new `def ... end` program replaces the running one, so towing and stopping
// are each one small program. The controller streams binary state packets on the same socket;
// a worker thread reads and discards them so its send buffer never fills.
#include <QString>
#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "rig/tow.h"

namespace finlab {

struct Ur5TowConfig {
    QString host;
    quint16 port = 30002;
    int connect_timeout_ms = 3000;
    TowLimits limits;  // every tow is checked against these before a byte is sent
    double acceleration_m_s2 = 0.5;
};

class Ur5Tow {
public:
    explicit Ur5Tow(Ur5TowConfig config);
    ~Ur5Tow();
    Ur5Tow(const Ur5Tow&) = delete;
    Ur5Tow& operator=(const Ur5Tow&) = delete;

    bool connect(QString* error);
    // Sends the stop program if a tow was started, then disconnects. Safe to call twice.
    void close();

    // Tool speed (m/s, base frame) held for the tow's duration, then a stop. Refused outside the limits.
    bool tow(const TowCommand& tow, QString* error);
    bool stop(QString* error);

    bool connected() const { return connected_.load(); }
    quint64 bytesDiscarded() const { return discarded_.load(); }

    static QString towProgram(const std::array<double, 3>& v, double acceleration, double duration_s);
    static QString stopProgram(double acceleration);

private:
    bool send(const QString& program, QString* error);
    void run();

    Ur5TowConfig config_;
    std::thread worker_;
    std::atomic<bool> quit_{false}, connected_{false};
    std::atomic<quint64> discarded_{0};
    std::atomic<bool> towing_{false};

    std::mutex mutex_;
    std::condition_variable cv_;
    enum class State { Connecting, Up, Failed } state_ = State::Connecting;
    QString failure_;
    std::deque<QByteArray> outgoing_;
    quint64 queued_ = 0, written_ = 0, failed_writes_ = 0;
};

}  // namespace finlab
