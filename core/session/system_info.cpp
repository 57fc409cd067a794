#include "session/system_info.h"

#include <Eigen/Core>
#include <QSerialPortInfo>
#include <modbus-version.h>

#include "finlab_version.h"

namespace finlab {

QStringList libraryVersions()
{
    return {QStringLiteral("FinLab %1").arg(FINLAB_VERSION), QStringLiteral("Qt %1").arg(qVersion()),
            QStringLiteral("Eigen %1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION),
            QStringLiteral("libmodbus %1").arg(LIBMODBUS_VERSION_STRING)};
}

QStringList availableSerialPorts()
{
    QStringList ports;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
        ports << info.systemLocation();
    ports.sort();
    return ports;
}

}  // namespace finlab
