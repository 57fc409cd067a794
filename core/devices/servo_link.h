#pragma once
// The host side of the tail servo's serial line protocol (115200 8N1, lines end in \n):
// `W a b f`, `P theta`, `S`, `T ms`, `?` -> `STATUS a=.. b=.. f=.. theta=.. pulse_us=.. wd_ms=..
// uptime_ms=..`, `V` -> a version line; replies `OK` or `ERR <reason>`; `WATCHDOG` unsolicited.
//
// A reader thread owns the port: it matches replies to the one command in flight, keeps the
// firmware's watchdog fed with `?` well inside its timeout while the host has nothing to say,
// and notices a dead link (no line for dead_after_ms). Every command is checked against the
// rig's limits before it leaves the host; a refused command is reported, never changed.
#include <QString>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "rig/rig_limits.h"

namespace finlab {

struct ServoStatus {
    bool valid = false;
    double a_deg = 0, b_deg = 0, f_hz = 0, theta_deg = 0;
    int pulse_us = 0, watchdog_ms = 0;
    quint64 uptime_ms = 0;
};
// Parses a STATUS line; false when it is not one.
bool parseServoStatus(const QString& line, ServoStatus* out);

struct ServoLinkConfig {
    QString port;
    int watchdog_ms = 1000;      // sent with T at open
    int keepalive_ms = 250;      // `?` when the host has been silent this long
    int reply_timeout_ms = 500;
    int dead_after_ms = 1000;    // no line at all for this long: the link is dead
    int boot_wait_ms = 3000;     // opening the port resets an Uno; its bootloader takes ~1.5 s
};

class ServoLink {
public:
    ServoLink(ServoLinkConfig config, RigLimits limits);
    ~ServoLink();
    ServoLink(const ServoLink&) = delete;
    ServoLink& operator=(const ServoLink&) = delete;

    // Opens the port, waits for the version line, sets the watchdog timeout and centres.
    bool open(QString* error);
    // Centres (S) and closes. Safe to call twice.
    void close();

    bool setWaveform(const TailWaveform& w, QString* error);
    bool hold(double theta_deg, QString* error);
    bool centre(QString* error);  // S: stop and centre
    bool requestStatus(ServoStatus* status, QString* error);
    // Sends S without waiting for a reply: for a link that stopped answering, whose firmware may
    // still hear the host. False when the line cannot even be written.
    bool stopUnconfirmed();

    QString version() const;
    ServoStatus lastStatus() const;
    bool alive() const;
    int watchdogTrips() const { return watchdog_trips_.load(); }
    QString port() const { return config_.port; }
    static QString formatNumber(double v);

private:
    enum class Expect { Ack, Status, Version };
    bool transact(const QString& line, Expect expect, QString* reply, QString* error);
    bool sendLine(const QString& line);  // with mutex_ held
    void readerLoop();
    void dispatch(const QString& line);  // with mutex_ held

    ServoLinkConfig config_;
    RigLimits limits_;
    int fd_ = -1;
    std::thread reader_;
    std::atomic<bool> quit_{false};
    std::atomic<int> watchdog_trips_{0};

    mutable std::mutex mutex_;
    std::condition_variable cv_;
    bool busy_ = false, async_ = false, answered_ = false;
    int waiting_ = 0;  // callers waiting to send: the keep-alive gives way to them
    Expect expect_ = Expect::Ack;
    QString answer_;
    std::chrono::steady_clock::time_point deadline_, last_sent_, last_line_;
    ServoStatus status_;
    QString version_;
};

}  // namespace finlab
