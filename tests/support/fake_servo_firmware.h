#pragma once
// A stand-in for the tail servo's Arduino firmware on a pseudo-terminal: the same ASCII line
// protocol (W a b f, P theta, S, T ms, ?, V; OK / ERR <reason>; STATUS ...; WATCHDOG), with the
// watchdog in wall time. It records every line it receives so tests can check what the host sent.
#include <QString>
#include <QStringList>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace finlab::testing {

class FakeServoFirmware {
public:
    FakeServoFirmware() = default;
    ~FakeServoFirmware();

    bool open(QString* error);
    QString portPath() const { return slave_path_; }

    // A dead link: lines are still read (and recorded) but nothing is answered.
    void setSilent(bool silent) { silent_ = silent; }

    QStringList received() const;
    int watchdogTrips() const { return watchdogs_.load(); }
    double a() const;
    double b() const;
    double f() const;
    double theta() const;  // the held angle, or b while flapping
    int watchdogMs() const;

    static constexpr const char* kVersion = "FINLAB-SERVO 1.0 (fake)";

private:
    void run();
    void handle(const QString& line);
    void reply(const QString& line);

    int master_ = -1, slave_ = -1;
    QString slave_path_;
    std::thread thread_;
    std::atomic<bool> quit_{false}, silent_{false};
    std::atomic<int> watchdogs_{0};

    mutable std::mutex mutex_;
    QStringList received_;
    double a_ = 0, b_ = 0, f_ = 0, hold_ = 0;
    int wd_ms_ = 1000;
    bool tripped_ = false;
    std::chrono::steady_clock::time_point last_valid_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace finlab::testing
