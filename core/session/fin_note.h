#pragma once
// The operator's swim-ability note for the fin a session was run with, as in the paper's fin
// table (does the robot swim with it; why not). Stored in the session's folder as fin_note.json
// so that it travels with the data.
#include <QString>
#include <optional>

namespace finlab {

struct FinNote {
    std::optional<bool> swims;  // unset: not tried
    QString note;

    bool isEmpty() const { return !swims && note.isEmpty(); }
    // A folder without fin_note.json has an empty note; a malformed file is an error.
    static bool read(const QString& dir, FinNote* out, QString* error);
    bool write(const QString& dir, QString* error) const;
};

}  // namespace finlab
