#include "fake_servo_firmware.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace finlab::testing {

FakeServoFirmware::~FakeServoFirmware()
{
    quit_ = true;
    if (thread_.joinable())
        thread_.join();
    if (master_ >= 0)
        ::close(master_);
    if (slave_ >= 0)
        ::close(slave_);
}

bool FakeServoFirmware::open(QString* error)
{
    char name[128] = {};
    termios tio{};
    cfmakeraw(&tio);
    if (::openpty(&master_, &slave_, name, &tio, nullptr) != 0) {
        *error = QStringLiteral("openpty: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    slave_path_ = QString::fromLocal8Bit(name);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    last_valid_ = started_ = std::chrono::steady_clock::now();
    thread_ = std::thread([this] { run(); });
    return true;
}

QStringList FakeServoFirmware::received() const { std::lock_guard l(mutex_); return received_; }
double FakeServoFirmware::a() const { std::lock_guard l(mutex_); return a_; }
double FakeServoFirmware::b() const { std::lock_guard l(mutex_); return b_; }
double FakeServoFirmware::f() const { std::lock_guard l(mutex_); return f_; }
double FakeServoFirmware::theta() const { std::lock_guard l(mutex_); return a_ > 0 ? b_ : hold_; }
int FakeServoFirmware::watchdogMs() const { std::lock_guard l(mutex_); return wd_ms_; }

void FakeServoFirmware::reply(const QString& line)
{
    if (silent_)
        return;
    const QByteArray bytes = (line + QLatin1Char('\n')).toLatin1();
    (void)!::write(master_, bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

void FakeServoFirmware::run()
{
    QByteArray pending;
    char buf[256];
    while (!quit_) {
        pollfd p{master_, POLLIN, 0};
        if (::poll(&p, 1, 5) > 0 && (p.revents & POLLIN)) {
            const ssize_t n = ::read(master_, buf, sizeof buf);
            if (n > 0)
                pending.append(buf, n);
        }
        int nl;
        while ((nl = pending.indexOf('\n')) >= 0) {
            QString line = QString::fromLatin1(pending.left(nl));
            pending.remove(0, nl + 1);
            line.remove(QLatin1Char('\r'));
            handle(line);
        }
        std::lock_guard l(mutex_);
        const auto silent_ms =
            std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - last_valid_).count();
        if (!tripped_ && silent_ms > wd_ms_) {
            tripped_ = true;
            a_ = b_ = f_ = hold_ = 0;
            ++watchdogs_;
            if (!silent_) {
                const char w[] = "WATCHDOG\n";
                (void)!::write(master_, w, sizeof w - 1);
            }
        }
    }
}

void FakeServoFirmware::handle(const QString& line)
{
    const QStringList parts = line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    std::unique_lock l(mutex_);
    received_ << line;
    if (parts.isEmpty())
        return;
    std::vector<double> v;
    for (int i = 1; i < parts.size(); ++i) {
        bool ok = false;
        v.push_back(parts[i].toDouble(&ok));
        if (!ok) {
            l.unlock();
            reply(QStringLiteral("ERR bad number"));
            return;
        }
    }
    const QString c = parts[0];
    QString answer = QStringLiteral("OK");
    if (c == QLatin1String("W") && v.size() == 3) {
        if (std::abs(v[1]) > 90 || v[0] < 0 || v[2] < 0)
            answer = QStringLiteral("ERR out of range");
        else
            a_ = v[0], b_ = v[1], f_ = v[2];
    } else if (c == QLatin1String("P") && v.size() == 1) {
        a_ = f_ = 0, b_ = 0, hold_ = v[0];
    } else if (c == QLatin1String("S") && v.empty()) {
        a_ = b_ = f_ = hold_ = 0;
    } else if (c == QLatin1String("T") && v.size() == 1) {
        if (v[0] < 100 || v[0] > 10000)
            answer = QStringLiteral("ERR out of range");
        else
            wd_ms_ = static_cast<int>(v[0]);
    } else if (c == QLatin1String("?") && v.empty()) {
        const double theta = a_ > 0 ? b_ : hold_;
        const auto up = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started_).count();
        answer = QStringLiteral("STATUS a=%1 b=%2 f=%3 theta=%4 pulse_us=%5 wd_ms=%6 uptime_ms=%7")
                     .arg(a_).arg(b_).arg(f_).arg(theta).arg(std::lround(1500 + theta * 1000 / 90)).arg(wd_ms_).arg(up);
    } else if (c == QLatin1String("V") && v.empty()) {
        answer = QString::fromLatin1(kVersion);
    } else {
        answer = QStringLiteral("ERR unknown command");
    }
    if (!answer.startsWith(QLatin1String("ERR"))) {
        last_valid_ = std::chrono::steady_clock::now();
        tripped_ = false;
    }
    l.unlock();
    reply(answer);
}

}  // namespace finlab::testing
