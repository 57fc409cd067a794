#pragma once
// The --rig argument: "sim" or a comma list of devices, e.g.
// "ft300:/dev/ttyUSB0,servo:/dev/ttyACM0,ur5:192.0.2.10".
#include <QString>

namespace finlab {

struct RigSpec {
    bool simulated = true;
    QString ft300_port;
    QString servo_port;
    QString ur5_host;
    quint16 ur5_port = 30002;

    // Empty on success; otherwise a message naming the part that is wrong.
    static QString parse(const QString& text, RigSpec* out);
    QString toString() const;
    // The simulator's tail, or the hardware rig's when it has a servo link (a sensor alone records).
    bool drivesTail() const { return simulated || !servo_port.isEmpty(); }
};

}  // namespace finlab
