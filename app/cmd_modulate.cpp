// finlab modulate: the paper's modulated sweeps at f = 1.4 Hz (amplitude only, or amplitude and
// offset), recorded with a, b and the cycle averages for the least-squares identification.
#include "command_line.h"
#include "commands.h"
#include "experiment_cli.h"
#include "experiments/profile_runner.h"

namespace finlab::cli {

int runModulate(const QStringList& args)
{
    const QString cmd = "modulate";
    QCommandLineParser p;
    RigOptions::addTo(p);
    p.addOption({"profile", "amplitude: b = 0, a = base + |swing sin(2 pi a_mod t)|; amplitude-offset: "
                            "b = b_amp sin(2 pi b_mod t), a = base + |(swing - |b|) sin(2 pi a_mod t)|.",
                 "amplitude|amplitude-offset"});
    p.addOption({"duration", "Length in s (default 200 for amplitude, 500 for amplitude-offset).", "S"});
    p.addOption({"out", "Output folder (metadata.json, samples.csv).", "DIR"});
    p.addOption({"f", "Flapping frequency in Hz (default 1.4).", "HZ"});
    p.addOption({"a-base", "Smallest amplitude in deg (default 20).", "DEG"});
    p.addOption({"a-swing", "Amplitude swing in deg (default 40).", "DEG"});
    p.addOption({"a-mod", "Amplitude modulation frequency in Hz (default 0.005, amplitude-offset 0.004).", "HZ"});
    p.addOption({"b-amp", "amplitude-offset: offset amplitude in deg (default 20).", "DEG"});
    p.addOption({"b-mod", "amplitude-offset: offset modulation frequency in Hz (default 0.002).", "HZ"});
    p.addOption({"tare", "Seconds of still tail averaged for the tare (default 2).", "S"});
    int code = 0;
    ProfileSession s;
    if (!beginProfileOptions(p, args, cmd, "Flap at a fixed frequency while the amplitude (and offset) follow the paper's "
                                           "modulation profiles; record every sample.", &s, &code))
        return code;
    QString message;
    ModulationProfile::Kind kind;
    if (!p.isSet("profile") || !ModulationProfile::parseKind(p.value("profile"), &kind))
        return fail(cmd, "--profile: give amplitude or amplitude-offset", kBadInput);
    ModulationProfile profile = kind == ModulationProfile::Kind::Amplitude ? ModulationProfile::amplitude()
                                                                           : ModulationProfile::amplitudeOffset();
    // The amplitude profile holds b at 0: an offset option would be silently ignored.
    for (const char* offset_option : {"b-amp", "b-mod"})
        if (kind == ModulationProfile::Kind::Amplitude && p.isSet(offset_option))
            return fail(cmd, QStringLiteral("--%1: only with --profile amplitude-offset (the amplitude profile holds b at 0)")
                                 .arg(QLatin1String(offset_option)),
                        kBadInput);
    if (!numberOption(p, "duration", &profile.duration_s, &message) || !numberOption(p, "f", &profile.f_hz, &message)
        || !numberOption(p, "a-base", &profile.a_base_deg, &message)
        || !numberOption(p, "a-swing", &profile.a_swing_deg, &message)
        || !numberOption(p, "a-mod", &profile.a_mod_hz, &message) || !numberOption(p, "b-amp", &profile.b_amp_deg, &message)
        || !numberOption(p, "b-mod", &profile.b_mod_hz, &message) || !numberOption(p, "tare", &s.tare_s, &message))
        return fail(cmd, message, kBadInput);
    s.duration_s = profile.duration_s;
    if (!endProfileOptions(p, profile.check(s.rig_options.limits()), &s, &code))
        return code;

    FollowMeter follow;
    s.parameters = profile.toJson();
    s.profile = [profile](double t) { return profile.at(t); };
    s.meters = {&follow};
    code = runProfileSession(s);
    if (code == kOk)
        out() << "cycle-averaged forward force vs a: r = " << QString::number(follow.forwardVsA(), 'f', 3)
              << (kind == ModulationProfile::Kind::AmplitudeOffset
                      ? "; lateral force vs b: r = " + QString::number(follow.lateralVsB(), 'f', 3)
                      : QString())
              << Qt::endl;
    return code;
}

}  // namespace finlab::cli
