#include "rig/sim/fin_preset.h"

#include <QStringList>

namespace finlab {

const std::vector<FinPreset>& finPresets()
{
    static const std::vector<FinPreset> presets = {
        {"acrylic-6.35-small", "Acrylic 6.35 mm, small", 6.35, 0.1983, true, 0.8},
        {"polyester-0.254-small", "Polyester 0.254 mm, small", 0.254, 0.2361, true, 0.7},
        {"polyester-0.254-large", "Polyester 0.254 mm, large", 0.254, 0.2647, true, 0.8},
        {"polyester-0.508-small", "Polyester 0.508 mm, small", 0.508, 0.2944, true, 0.85},
        {"polyester-0.508-large", "Polyester 0.508 mm, large", 0.508, 0.3154, true, 0.9},
        {"polyester-1.016-large", "Polyester 1.016 mm, large", 1.016, 0.551, true, 1.0},
        {"polyester-1.524-large", "Polyester 1.524 mm, large", 1.524, 1.157, false, 3.0},
    };
    return presets;
}

const FinPreset& defaultFinPreset() { return *findFinPreset(QStringLiteral("polyester-1.016-large")); }

const FinPreset* findFinPreset(const QString& name)
{
    for (const FinPreset& p : finPresets())
        if (p.name == name)
            return &p;
    return nullptr;
}

QStringList finPresetNames()
{
    QStringList names;
    for (const FinPreset& p : finPresets())
        names << p.name;
    return names;
}

}  // namespace finlab
