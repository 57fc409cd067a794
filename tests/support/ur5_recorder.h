#pragma once
// A loopback stand-in for the UR5 controller's port 30002: it accepts one client, streams state
// bytes to it as the controller does, and records every byte of URScript it receives.
#include <QTcpServer>
#include <QTcpSocket>
#include <atomic>
#include <future>
#include <mutex>
#include <thread>

namespace finlab::testing {

// Runs a QTcpServer in its own thread with blocking calls; records everything received. One
// made with HangUp takes the connection and closes it at once, as a controller powering down
// would: the rig opens, and a program sent after the tare finds no controller.
class RecordingServer {
public:
    enum Behaviour { Record, HangUp };
    explicit RecordingServer(Behaviour behaviour = Record)
    {
        std::promise<quint16> port;
        auto got = port.get_future();
        thread_ = std::thread([this, &port, behaviour] {
            QTcpServer server;
            server.listen(QHostAddress::LocalHost, 0);
            port.set_value(server.serverPort());
            if (!server.waitForNewConnection(5000))
                return;
            QTcpSocket* s = server.nextPendingConnection();
            if (behaviour == HangUp) {
                s->disconnectFromHost();
                if (s->state() != QAbstractSocket::UnconnectedState)
                    s->waitForDisconnected(1000);
                std::lock_guard lock(mutex_);
                closed_ = true;
                return;
            }
            const QByteArray state(1220, '\x10');  // a state packet's worth of bytes
            while (!quit_ && s->state() == QAbstractSocket::ConnectedState) {
                s->write(state);
                s->waitForBytesWritten(100);
                // waitForBytesWritten() may already have buffered what the client sent, and then
                // waitForReadyRead() waits for more: read whatever is buffered either way.
                s->waitForReadyRead(20);
                if (s->bytesAvailable() > 0) {
                    std::lock_guard lock(mutex_);
                    received_ += s->readAll();
                }
            }
            std::lock_guard lock(mutex_);
            received_ += s->readAll();
            closed_ = true;
        });
        port_ = got.get();
    }
    ~RecordingServer()
    {
        quit_ = true;
        thread_.join();
    }
    quint16 port() const { return port_; }
    QByteArray received() const { std::lock_guard lock(mutex_); return received_; }
    bool closed() const { std::lock_guard lock(mutex_); return closed_; }

private:
    std::thread thread_;
    std::atomic<bool> quit_{false};
    quint16 port_ = 0;
    mutable std::mutex mutex_;
    QByteArray received_;
    bool closed_ = false;
};

}  // namespace finlab::testing
