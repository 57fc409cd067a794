#include "devices/ur5_tow.h"

#include <QTcpSocket>
#include <chrono>
#include <cmath>

namespace finlab {

namespace {
QString num(double v) { return QString::number(v, 'f', 6); }
}  // namespace

Ur5Tow::Ur5Tow(Ur5TowConfig config) : config_(std::move(config)) {}

Ur5Tow::~Ur5Tow() { close(); }

QString Ur5Tow::towProgram(const std::array<double, 3>& v, double acceleration, double duration_s)
{
    return QStringLiteral("def finlab_tow():\n"
                          "  speedl([%1,%2,%3,0,0,0], %4, %5)\n"
                          "  stopl(%4)\n"
                          "end\n")
        .arg(num(v[0]), num(v[1]), num(v[2]), num(acceleration), num(duration_s));
}

QString Ur5Tow::stopProgram(double acceleration)
{
    return QStringLiteral("def finlab_stop():\n  stopl(%1)\nend\n").arg(num(acceleration));
}

bool Ur5Tow::connect(QString* error)
{
    if (worker_.joinable())
        return connected_;
    quit_ = false;
    state_ = State::Connecting;
    worker_ = std::thread([this] { run(); });
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return state_ != State::Connecting; });
    if (state_ == State::Failed) {
        if (error) *error = failure_;
        lock.unlock();
        worker_.join();
        return false;
    }
    return true;
}

void Ur5Tow::close()
{
    if (!worker_.joinable())
        return;
    if (towing_ && connected_)
        stop(nullptr);
    quit_ = true;
    cv_.notify_all();
    worker_.join();
    connected_ = false;
}

// The socket lives in the worker thread (Qt sockets belong to the thread that made them) and
// is used with the blocking waitFor* calls, so no event loop is needed.
void Ur5Tow::run()
{
    QTcpSocket socket;
    socket.connectToHost(config_.host, config_.port);
    if (!socket.waitForConnected(config_.connect_timeout_ms)) {
        std::lock_guard lock(mutex_);
        failure_ = QStringLiteral("UR5 at %1:%2: %3").arg(config_.host).arg(config_.port).arg(socket.errorString());
        state_ = State::Failed;
        cv_.notify_all();
        return;
    }
    {
        std::lock_guard lock(mutex_);
        state_ = State::Up;
        connected_ = true;
        cv_.notify_all();
    }
    for (;;) {
        QByteArray next;
        {
            std::lock_guard lock(mutex_);
            if (!outgoing_.empty()) {
                next = outgoing_.front();
                outgoing_.pop_front();
            } else if (quit_) {
                break;
            }
        }
        if (!next.isEmpty()) {
            const bool ok = socket.write(next) == next.size() && socket.waitForBytesWritten(1000);
            std::lock_guard lock(mutex_);
            ++written_;
            if (!ok)
                ++failed_writes_;
            cv_.notify_all();
            continue;
        }
        if (socket.waitForReadyRead(20) || socket.bytesAvailable() > 0)
            discarded_ += static_cast<quint64>(socket.readAll().size());  // state packets: not needed
        if (socket.state() != QAbstractSocket::ConnectedState) {
            connected_ = false;
            break;
        }
    }
    socket.disconnectFromHost();
    if (socket.state() != QAbstractSocket::UnconnectedState)
        socket.waitForDisconnected(500);
    connected_ = false;
    std::lock_guard lock(mutex_);
    written_ += outgoing_.size();  // never sent: counted so no sender waits forever
    failed_writes_ += outgoing_.size();
    outgoing_.clear();
    cv_.notify_all();
}

bool Ur5Tow::send(const QString& program, QString* error)
{
    if (!connected_) {
        if (error) *error = QStringLiteral("UR5 at %1:%2 is not connected").arg(config_.host).arg(config_.port);
        return false;
    }
    std::unique_lock lock(mutex_);
    const quint64 ticket = ++queued_;
    const quint64 failed_before = failed_writes_;
    outgoing_.push_back(program.toUtf8());
    cv_.wait_for(lock, std::chrono::seconds(2), [&] { return written_ >= ticket; });
    if (written_ < ticket || failed_writes_ > failed_before) {
        if (error) *error = QStringLiteral("UR5 at %1:%2: sending the program failed").arg(config_.host).arg(config_.port);
        return false;
    }
    return true;
}

bool Ur5Tow::tow(const TowCommand& tow, QString* error)
{
    if (const QString why = config_.limits.check(tow); !why.isEmpty()) {
        if (error) *error = QStringLiteral("UR5 tow refused: ") + why;
        return false;
    }
    if (!send(towProgram(tow.velocity_m_s, config_.acceleration_m_s2, tow.duration_s), error))
        return false;
    towing_ = true;
    return true;
}

bool Ur5Tow::stop(QString* error)
{
    if (!send(stopProgram(config_.acceleration_m_s2), error))
        return false;
    towing_ = false;
    return true;
}

}  // namespace finlab
