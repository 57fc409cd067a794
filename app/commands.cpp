#include "commands.h"

namespace finlab::cli {

const std::vector<Command>& commands()
{
    static const std::vector<Command> table = {
        {"record", "Flap the tail and record the sensor to a samples CSV.", runRecord},
        {"tune", "PID gains and robustness figures from a FOPDT model.", runTune},
        {"track", "Track a forward-force reference in closed loop.", runTrack},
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
