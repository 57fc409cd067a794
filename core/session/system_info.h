#pragma once
// What the About box and the rig panel show about the system: library versions and the serial
// ports present now.
#include <QStringList>

namespace finlab {

// "FinLab 0.1.0", "Qt 6.4.2", "Eigen 3.4.0", "libmodbus 3.1.6" (the versions built against;
// Qt's is the one running).
QStringList libraryVersions();

// System names of the serial ports present, e.g. "/dev/ttyUSB0", sorted.
QStringList availableSerialPorts();

}  // namespace finlab
