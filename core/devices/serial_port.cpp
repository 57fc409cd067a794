#include "devices/serial_port.h"

#include <QFile>
#include <QFileInfo>
#include <QElapsedTimer>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace finlab {

namespace {
speed_t speedFor(int baud)
{
    switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: return B0;
    }
}
}  // namespace

int openRawSerial(const QString& path, int baud, QString* error)
{
    const speed_t speed = speedFor(baud);
    if (speed == B0) {
        if (error) *error = QStringLiteral("%1: unsupported baud rate %2").arg(path).arg(baud);
        return -1;
    }
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        if (error) *error = QStringLiteral("cannot open %1: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        return -1;
    }
    termios tio{};
    if (tcgetattr(fd, &tio) != 0) {
        if (error) *error = QStringLiteral("%1 is not a serial port: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        ::close(fd);
        return -1;
    }
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
    if (tcsetattr(fd, TCSANOW, &tio) != 0) {
        if (error) *error = QStringLiteral("cannot configure %1: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        ::close(fd);
        return -1;
    }
    return fd;
}

int waitReadable(int fd, int timeout_ms)
{
    pollfd p{fd, POLLIN, 0};
    for (;;) {
        const int r = ::poll(&p, 1, timeout_ms);
        if (r < 0 && errno == EINTR)
            continue;
        if (r < 0)
            return -1;
        if (r == 0)
            return 0;
        if (p.revents & (POLLERR | POLLNVAL))
            return -1;
        return 1;  // POLLIN or POLLHUP: a read tells which
    }
}

bool writeAll(int fd, const char* data, std::size_t size, int timeout_ms)
{
    QElapsedTimer timer;
    timer.start();
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n > 0) {
            data += n;
            size -= static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EINTR)
            return false;
        if (timer.elapsed() > timeout_ms)
            return false;
        pollfd p{fd, POLLOUT, 0};
        ::poll(&p, 1, 10);
    }
    return true;
}

QString usbLatencyWarning(const QString& port, int* latency_ms, const QString& sysfs_root)
{
    if (latency_ms) *latency_ms = -1;
    const QString name = QFileInfo(QFileInfo(port).canonicalFilePath().isEmpty() ? port : QFileInfo(port).canonicalFilePath()).fileName();
    if (!name.startsWith(QLatin1String("ttyUSB")))
        return {};
    QFile f(sysfs_root + QLatin1Char('/') + name + QStringLiteral("/latency_timer"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    bool ok = false;
    const int ms = QString::fromLatin1(f.readAll()).trimmed().toInt(&ok);
    if (!ok)
        return {};
    if (latency_ms) *latency_ms = ms;
    if (ms <= 2)
        return {};
    return QStringLiteral("the USB latency timer of %1 is %2 ms: the 100 Hz stream arrives in bursts capped near %3 frames/s; "
                          "set it to 1 (echo 1 > %4)")
        .arg(name).arg(ms).arg(static_cast<int>(1000.0 / ms)).arg(f.fileName());
}

}  // namespace finlab
