#include "commands.h"

namespace finlab::cli {

const std::vector<Command>& commands()
{
    static const std::vector<Command> table = {
        {"record", "Flap the tail and record the sensor to a samples CSV.", runRecord},
        {"probe", "Identify the hardware: FT300 firmware, serial number, year; servo firmware.", runProbe},
        {"sweep", "Run a resumable sweep of (a, b, f) tests (paper grid, adaptive, or a plan file).", runSweep},
        {"modulate", "Record the paper's amplitude (and offset) modulated sweeps.", runModulate},
        {"step", "Record amplitude or offset step responses at an operating point.", runStep},
        {"fit", "Least-squares static model of a column on terms of a and b; --compare for the paper's baskets.", runFit},
        {"fit-step", "FOPDT model K e^(-Ls)/(tau s+1) fitted to step tests.", runFitStep},
        {"plot", "Render columns of a CSV to PNG, SVG or PDF (no display needed).", runPlot},
        {"tune", "PID gains and robustness figures from a FOPDT model.", runTune},
        {"track", "Track a forward-force reference in closed loop.", runTrack},
        {"report", "PDF report of a session folder: metadata, notes, plots and tables.", runReport},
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
