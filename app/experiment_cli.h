#pragma once
// Pieces the experiment commands (sweep, modulate, step) share: the session's samples recorder,
// the rig options stored in a session, and how durations are printed.
#include <QJsonObject>
#include <QString>
#include <functional>
#include <vector>

#include "output_claim.h"
#include "rig/acquisition.h"
#include "rig_options.h"

namespace finlab::cli {

// The rig options a session was started with, to resume it on the same rig.
QJsonObject rigOptionsJson(const RigOptions& o);
// Fills *o from a session's stored options. Options the user set on the command line must agree
// with the stored ones: returns the message naming the first that does not.
QString rigOptionsFromJson(const QJsonObject& stored, const QCommandLineParser& p, RigOptions* o);

// The part of `modulate` and `step` after their options: opens the rig, tares, writes
// DIR/metadata.json and DIR/samples.csv (standard columns, then magnitude_cycle_N and
// angle_cycle_deg) while `profile` drives the tail for `duration_s`. `meters` see every sample.
// Returns the exit code; the tail is centred on every path.
struct ProfileSession {
    QString command;
    RigOptions rig_options;
    QString dir;
    double tare_s = 2.0;
    QJsonObject parameters;
    std::function<TailWaveform(double)> profile;
    double duration_s = 0.0;
    std::vector<SampleConsumer*> meters;
    OutputLock out_lock;  // DIR.lock, held from endProfileOptions to the end of the run
};
int runProfileSession(const ProfileSession& s);

// How `modulate` and `step` begin and end reading their arguments, around their own options.
// beginProfileOptions parses them and reads the rig options into *s. endProfileOptions checks
// the profile (`profile_check`: the profile's check against s->rig_options.limits(), empty when
// it fits), s->duration_s, --out and --tare, and then claims --out as the session's folder. Both
// return false when the command is to exit, with *exit_code set: 0 after --help, 2 after bad
// input or a folder in use, 1 when the folders above --out cannot be made (the message on
// stderr).
bool beginProfileOptions(QCommandLineParser& p, const QStringList& args, const QString& command,
                         const QString& description, ProfileSession* s, int* exit_code);
bool endProfileOptions(const QCommandLineParser& p, const QString& profile_check, ProfileSession* s, int* exit_code);

// "1:02:03" or "4.2 s".
QString formatDuration(double seconds);

}  // namespace finlab::cli
