#include "commands.h"

namespace finlab::cli {

const std::vector<Command>& commands()
{
    static const std::vector<Command> table = {
        {"record", "Flap the tail and record the sensor to a samples CSV.", runRecord},
        {"fit", "Least-squares static model of a column on terms of a and b; --compare for the paper's baskets.", runFit},
        {"fit-step", "FOPDT model K e^(-Ls)/(tau s+1) fitted to step tests.", runFitStep},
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
