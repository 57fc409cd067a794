#pragma once
// The seven fin designs of the paper's fin table. The simulated tank scales its thrust so that
// each preset's mean force at the best regime (60 deg, 0 deg, 1.4 Hz) is the one the paper measured.
#include <QString>
#include <vector>

namespace finlab {

struct FinPreset {
    QString name;          // command-line and settings key, e.g. "polyester-1.016-large"
    QString label;         // for people: "Polyester 1.016 mm, large"
    double thickness_mm = 0.0;
    double best_force_N = 0.0;  // paper's mean generated force at the best regime
    bool swims = true;          // paper's swim test; the 1.524 mm fin is too stiff
    // Side-force swing relative to the default fin: a stiff fin turns the body with the tail.
    double lateral_swing_factor = 1.0;
};

const std::vector<FinPreset>& finPresets();
const FinPreset& defaultFinPreset();
// nullptr when there is no preset of that name.
const FinPreset* findFinPreset(const QString& name);
QStringList finPresetNames();

}  // namespace finlab
