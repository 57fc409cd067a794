// finlab step: amplitude or offset steps at an operating point, repeated, for the FOPDT fits of
// the force magnitude and angle.
#include "command_line.h"
#include "commands.h"
#include "experiment_cli.h"
#include "experiments/profile_runner.h"

namespace finlab::cli {

int runStep(const QStringList& args)
{
    const QString cmd = "step";
    QCommandLineParser p;
    RigOptions::addTo(p);
    p.addOption({"kind", "amplitude (steps a) or offset (steps b).", "amplitude|offset"});
    p.addOption({"from", "Value before the step, deg.", "X"});
    p.addOption({"to", "Value after the step, deg.", "Y"});
    p.addOption({"a", "Amplitude in deg during offset steps (default 40).", "DEG"});
    p.addOption({"b", "Offset in deg during amplitude steps (default 0).", "DEG"});
    p.addOption({"f", "Frequency in Hz (default 1.4).", "HZ"});
    p.addOption({"pre", "Seconds before each step (default 5).", "S"});
    p.addOption({"post", "Seconds after each step (default 10).", "S"});
    p.addOption({"repeats", "Number of steps (default 1); the value returns to --from between them.", "N"});
    p.addOption({"out", "Output folder (metadata.json, samples.csv).", "DIR"});
    p.addOption({"tare", "Seconds of still tail averaged for the tare (default 2).", "S"});
    int code = 0;
    ProfileSession s;
    if (!beginProfileOptions(p, args, cmd, "Step the amplitude or the offset at an operating point and record every sample "
                                           "with the cycle-averaged force magnitude and angle.", &s, &code))
        return code;
    QString message;
    StepProfile step;
    if (!p.isSet("kind") || !StepProfile::parseKind(p.value("kind"), &step.kind))
        return fail(cmd, "--kind: give amplitude or offset", kBadInput);
    if (!p.isSet("from") || !p.isSet("to"))
        return fail(cmd, "--from and --to: give the values before and after the step", kBadInput);
    const char* stepped = step.kind == StepProfile::Kind::Amplitude ? "a" : "b";
    if (p.isSet(stepped))
        return fail(cmd, QStringLiteral("--%1: %2 steps set %1 with --from and --to").arg(stepped, p.value("kind")), kBadInput);
    step.operating_point = {step.kind == StepProfile::Kind::Amplitude ? 0.0 : 40.0, 0.0, 1.4};
    qint64 repeats = 1;
    if (!numberOption(p, "from", &step.from, &message) || !numberOption(p, "to", &step.to, &message)
        || !numberOption(p, "a", &step.operating_point.a_deg, &message)
        || !numberOption(p, "b", &step.operating_point.b_deg, &message)
        || !numberOption(p, "f", &step.operating_point.f_hz, &message) || !numberOption(p, "pre", &step.pre_s, &message)
        || !numberOption(p, "post", &step.post_s, &message) || !integerOption(p, "repeats", &repeats, &message)
        || !numberOption(p, "tare", &s.tare_s, &message))
        return fail(cmd, message, kBadInput);
    if (repeats < 1 || repeats > 10000)
        return fail(cmd, "--repeats: must be between 1 and 10000", kBadInput);
    step.repeats = static_cast<int>(repeats);
    s.duration_s = step.durationS();
    if (!endProfileOptions(p, step.check(s.rig_options.limits()), &s, &code))
        return code;

    StepLevelMeter levels(step);
    s.parameters = step.toJson();
    s.profile = [step](double t) { return step.at(t); };
    s.meters = {&levels};
    code = runProfileSession(s);
    if (code != kOk)
        return code;
    const std::vector<StepLevels> l = levels.levels();
    for (std::size_t k = 0; k < l.size(); ++k)
        out() << "step " << k + 1 << " at t = " << step.stepTimeS(static_cast<int>(k)) << " s: magnitude "
              << QString::number(l[k].magnitude_before_N, 'f', 4) << " -> " << QString::number(l[k].magnitude_after_N, 'f', 4)
              << " N, angle " << QString::number(l[k].angle_before_deg, 'f', 2) << " -> "
              << QString::number(l[k].angle_after_deg, 'f', 2) << " deg (means of the last 2 s)" << Qt::endl;
    return kOk;
}

}  // namespace finlab::cli
