#include "devices/servo_link.h"

#include <QRegularExpression>
#include <cerrno>
#include <unistd.h>

#include "devices/serial_port.h"

namespace finlab {

namespace {
using Clock = std::chrono::steady_clock;
constexpr int kBaud = 115200;
}  // namespace

bool parseServoStatus(const QString& line, ServoStatus* out)
{
    if (!line.startsWith(QLatin1String("STATUS ")))
        return false;
    ServoStatus s;
    int found = 0;
    for (const QString& field : line.mid(7).split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        const int eq = field.indexOf(QLatin1Char('='));
        if (eq <= 0)
            continue;
        const QString key = field.left(eq);
        bool ok = false;
        const double v = field.mid(eq + 1).toDouble(&ok);
        if (!ok)
            return false;
        ++found;
        if (key == QLatin1String("a")) s.a_deg = v;
        else if (key == QLatin1String("b")) s.b_deg = v;
        else if (key == QLatin1String("f")) s.f_hz = v;
        else if (key == QLatin1String("theta")) s.theta_deg = v;
        else if (key == QLatin1String("pulse_us")) s.pulse_us = static_cast<int>(v);
        else if (key == QLatin1String("wd_ms")) s.watchdog_ms = static_cast<int>(v);
        else if (key == QLatin1String("uptime_ms")) s.uptime_ms = static_cast<quint64>(v);
        else --found;
    }
    s.valid = found == 7;
    *out = s;
    return s.valid;
}

ServoLink::ServoLink(ServoLinkConfig config, RigLimits limits) : config_(std::move(config)), limits_(limits) {}

ServoLink::~ServoLink() { close(); }

QString ServoLink::formatNumber(double v) { return QString::number(v, 'g', 10); }

bool ServoLink::open(QString* error)
{
    if (fd_ >= 0)
        return true;
    const int fd = openRawSerial(config_.port, kBaud, error);
    if (fd < 0) {
        if (error) *error = QStringLiteral("servo link: ") + *error;
        return false;
    }
    {
        std::lock_guard lock(mutex_);
        fd_ = fd;
        last_line_ = last_sent_ = Clock::now();
        busy_ = false;
    }
    quit_ = false;
    reader_ = std::thread([this] { readerLoop(); });

    // The Uno resets when the port opens: ask for the version until its bootloader is done.
    const auto give_up = Clock::now() + std::chrono::milliseconds(config_.boot_wait_ms);
    QString reply, why;
    bool answered = false;
    while (!answered && Clock::now() < give_up)
        answered = transact(QStringLiteral("V"), Expect::Version, &reply, &why);
    if (!answered) {
        if (error) *error = QStringLiteral("servo link: no firmware answers on %1 (115200 8N1): %2").arg(config_.port, why);
        close();
        return false;
    }
    if (!transact(QStringLiteral("T %1").arg(config_.watchdog_ms), Expect::Ack, &reply, error)
        || !transact(QStringLiteral("S"), Expect::Ack, &reply, error)) {
        close();
        return false;
    }
    return true;
}

void ServoLink::close()
{
    if (fd_ < 0)
        return;
    if (reader_.joinable()) {
        QString reply;
        if (alive())
            transact(QStringLiteral("S"), Expect::Ack, &reply, nullptr);  // centred on the way out
        quit_ = true;
        reader_.join();
    }
    std::lock_guard lock(mutex_);
    ::close(fd_);
    fd_ = -1;
    busy_ = false;
    cv_.notify_all();
}

bool ServoLink::sendLine(const QString& line)
{
    const QByteArray bytes = (line + QLatin1Char('\n')).toLatin1();
    last_sent_ = Clock::now();
    return writeAll(fd_, bytes.constData(), static_cast<std::size_t>(bytes.size()), 200);
}

bool ServoLink::transact(const QString& line, Expect expect, QString* reply, QString* error)
{
    std::unique_lock lock(mutex_);
    // A keep-alive may be in flight: it is answered or expires within one reply timeout.
    const auto free_by = Clock::now() + std::chrono::milliseconds(2 * config_.reply_timeout_ms + 50);
    ++waiting_;
    const bool free = cv_.wait_until(lock, free_by, [this] { return !busy_ || quit_; });
    --waiting_;
    if (!free || quit_ || fd_ < 0) {
        if (error) *error = QStringLiteral("servo link on %1 is busy or closed; '%2' not sent").arg(config_.port, line);
        return false;
    }
    busy_ = true;
    async_ = false;
    answered_ = false;
    expect_ = expect;
    const auto deadline = Clock::now() + std::chrono::milliseconds(config_.reply_timeout_ms);
    deadline_ = deadline;
    if (!sendLine(line)) {
        busy_ = false;
        cv_.notify_all();
        if (error) *error = QStringLiteral("servo link on %1: writing '%2' failed").arg(config_.port, line);
        return false;
    }
    cv_.wait_until(lock, deadline, [this] { return answered_; });
    busy_ = false;
    cv_.notify_all();
    if (!answered_) {
        if (error) *error = QStringLiteral("no answer from the servo firmware on %1 to '%2' within %3 ms")
                               .arg(config_.port, line).arg(config_.reply_timeout_ms);
        return false;
    }
    if (answer_.startsWith(QLatin1String("ERR"))) {
        if (error) *error = QStringLiteral("the servo firmware refused '%1': %2").arg(line, answer_);
        return false;
    }
    if (reply) *reply = answer_;
    return true;
}

void ServoLink::dispatch(const QString& line)
{
    last_line_ = Clock::now();
    bool matches = false;
    if (line == QLatin1String("WATCHDOG")) {
        ++watchdog_trips_;
        return;
    }
    if (line.startsWith(QLatin1String("STATUS"))) {
        ServoStatus s;
        if (parseServoStatus(line, &s))
            status_ = s;
        matches = expect_ == Expect::Status;
    } else if (line == QLatin1String("OK")) {
        matches = expect_ == Expect::Ack;
    } else if (line.startsWith(QLatin1String("ERR"))) {
        matches = true;
    } else if (!line.isEmpty()) {
        matches = expect_ == Expect::Version;
        if (matches)
            version_ = line;
    }
    if (!busy_ || !matches)
        return;  // a stray line (e.g. a late reply after a timeout): ignored
    if (async_) {
        busy_ = false;  // the keep-alive `?` was answered
    } else {
        answered_ = true;
        answer_ = line;
    }
    cv_.notify_all();
}

void ServoLink::readerLoop()
{
    QByteArray pending;
    char buf[256];
    while (!quit_) {
        const int r = waitReadable(fd_, 10);
        if (r > 0) {
            const ssize_t n = ::read(fd_, buf, sizeof buf);
            if (n > 0)
                pending.append(buf, n);
        }
        std::lock_guard lock(mutex_);
        int nl;
        while ((nl = pending.indexOf('\n')) >= 0) {
            QString line = QString::fromLatin1(pending.left(nl));
            pending.remove(0, nl + 1);
            line.remove(QLatin1Char('\r'));
            dispatch(line.trimmed());
        }
        if (pending.size() > 4096)
            pending.clear();  // no line end in sight: not our firmware
        const auto now = Clock::now();
        if (busy_ && async_ && now > deadline_) {
            busy_ = false;  // keep-alive unanswered; alive() will tell
            cv_.notify_all();
        }
        if (!busy_ && waiting_ == 0 && now - last_sent_ >= std::chrono::milliseconds(config_.keepalive_ms)) {
            busy_ = async_ = true;
            expect_ = Expect::Status;
            deadline_ = now + std::chrono::milliseconds(config_.reply_timeout_ms);
            if (!sendLine(QStringLiteral("?")))
                busy_ = false;
        }
    }
}

bool ServoLink::setWaveform(const TailWaveform& w, QString* error)
{
    const QString why = limits_.check(w);
    if (!why.isEmpty()) {
        if (error) *error = QStringLiteral("servo command refused before sending: ") + why;
        return false;
    }
    QString reply;
    return transact(QStringLiteral("W %1 %2 %3").arg(formatNumber(w.a_deg), formatNumber(w.b_deg), formatNumber(w.f_hz)),
                    Expect::Ack, &reply, error);
}

bool ServoLink::hold(double theta_deg, QString* error)
{
    const QString why = limits_.checkAngle(theta_deg);
    if (!why.isEmpty()) {
        if (error) *error = QStringLiteral("servo command refused before sending: ") + why;
        return false;
    }
    QString reply;
    return transact(QStringLiteral("P %1").arg(formatNumber(theta_deg)), Expect::Ack, &reply, error);
}

bool ServoLink::centre(QString* error)
{
    QString reply;
    return transact(QStringLiteral("S"), Expect::Ack, &reply, error);
}

bool ServoLink::stopUnconfirmed()
{
    std::lock_guard lock(mutex_);
    // A reply arriving later finds no caller waiting for it and is dropped as a stray line.
    return fd_ >= 0 && sendLine(QStringLiteral("S"));
}

bool ServoLink::requestStatus(ServoStatus* status, QString* error)
{
    QString reply;
    if (!transact(QStringLiteral("?"), Expect::Status, &reply, error))
        return false;
    if (parseServoStatus(reply, status))
        return true;
    if (error) *error = QStringLiteral("servo link on %1: malformed status line '%2'").arg(config_.port, reply);
    return false;
}

QString ServoLink::version() const { std::lock_guard l(mutex_); return version_; }
ServoStatus ServoLink::lastStatus() const { std::lock_guard l(mutex_); return status_; }

bool ServoLink::alive() const
{
    std::lock_guard l(mutex_);
    return fd_ >= 0 && Clock::now() - last_line_ < std::chrono::milliseconds(config_.dead_after_ms);
}

}  // namespace finlab
