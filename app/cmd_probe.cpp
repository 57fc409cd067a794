// finlab probe: ask the hardware who it is, without streaming or moving anything.
#include "command_line.h"
#include "commands.h"
#include "devices/ft300_sensor.h"
#include "devices/serial_port.h"
#include "devices/servo_link.h"
#include "rig/rig_spec.h"

namespace finlab::cli {

int runProbe(const QStringList& args)
{
    const QString cmd = "probe";
    QCommandLineParser p;
    p.addOption({"rig", "The hardware: ft300:PORT[,servo:PORT].", "RIG"});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Print the FT300's firmware version, serial number and production year (and the servo\n"
                     "firmware's version line with servo:PORT). Exit 1 when nothing answers.",
                     &code))
        return code;
    if (!p.isSet("rig"))
        return fail(cmd, "--rig: give the hardware, e.g. --rig ft300:/dev/ttyUSB0", kBadInput);
    RigSpec spec;
    const QString message = RigSpec::parse(p.value("rig"), &spec);
    if (!message.isEmpty())
        return fail(cmd, message, kBadInput);
    if (spec.simulated)
        return fail(cmd, "--rig: probe needs hardware (ft300:PORT), not the simulator", kBadInput);

    Ft300Config config;
    config.port = spec.ft300_port;
    Ft300Sensor sensor(config);
    Ft300Info info;
    QString error;
    if (!sensor.probe(&info, &error))
        return fail(cmd, error, kRuntimeFailure);
    out() << "FT300 on " << spec.ft300_port << Qt::endl;
    out() << "  firmware: " << info.firmware << Qt::endl;
    out() << "  serial number: " << (info.serial.isEmpty() ? QStringLiteral("unknown") : info.serial) << Qt::endl;
    out() << "  production year: " << info.production_year << Qt::endl;
    const QString latency = usbLatencyWarning(spec.ft300_port);
    if (!latency.isEmpty())
        err() << "finlab probe: warning: " << latency << Qt::endl;

    if (!spec.servo_port.isEmpty()) {
        ServoLinkConfig servo_config;
        servo_config.port = spec.servo_port;
        ServoLink servo(servo_config, RigLimits{});
        if (!servo.open(&error))
            return fail(cmd, error, kRuntimeFailure);
        out() << "servo firmware on " << spec.servo_port << ": " << servo.version() << Qt::endl;
        servo.close();
    }
    return kOk;
}

}  // namespace finlab::cli
