#include "commands.h"

namespace finlab::cli {

const std::vector<Command>& commands()
{
    static const std::vector<Command> table = {
        {"record", "Flap the tail and record the sensor to a samples CSV.", runRecord},
        {"probe", "Identify the hardware: FT300 firmware, serial number, year; servo firmware.", runProbe},
    };
    return table;
}

const Command* findCommand(const QString& name)
{
    for (const Command& c : commands())
        if (name == QLatin1String(c.name))
            return &c;
    return nullptr;
}

}  // namespace finlab::cli
