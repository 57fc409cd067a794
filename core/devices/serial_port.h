#pragma once
// Small POSIX serial helpers shared by the device links (termios: libmodbus does the same for
// the FT300; QSerialPort would need an event loop in each reader thread).
#include <QString>

namespace finlab {

// Opens `path` raw 8N1 at `baud`, non-blocking, without becoming its controlling terminal.
// Returns the descriptor, or -1 with *error naming the port.
int openRawSerial(const QString& path, int baud, QString* error);

// Waits up to timeout_ms for the descriptor to become readable. -1 on error, 0 timeout, 1 ready.
int waitReadable(int fd, int timeout_ms);

// Writes all bytes, waiting while the output buffer is full. False on an error.
bool writeAll(int fd, const char* data, std::size_t size, int timeout_ms = 1000);

// When `port` is (or links to) a /dev/ttyUSBn whose FTDI latency timer is above 2 ms, the
// message to show: at 16 ms (the default) the 100 Hz stream arrives in bursts capped near
// 62 frames/s. Empty otherwise. `*latency_ms` gets the value read, or -1.
QString usbLatencyWarning(const QString& port, int* latency_ms = nullptr,
                          const QString& sysfs_root = QStringLiteral("/sys/bus/usb-serial/devices"));

}  // namespace finlab
