#include "wizards/outage_text.h"

#include <QCoreApplication>

namespace finlab::ui {

QString outageLostText(const QString& why, OutagePhase phase)
{
    return (phase == OutagePhase::Tare
                ? QCoreApplication::translate("OutageText", "The rig has lost a device: %1. The tail is centred; the tare "
                                                            "is taken again when it is back (waiting up to two minutes).")
                : QCoreApplication::translate("OutageText", "The rig has lost a device: %1. The tail is centred; the test in "
                                                            "progress is run again when it is back (waiting up to two "
                                                            "minutes)."))
        .arg(why);
}

QString outageBackText(OutagePhase phase)
{
    return phase == OutagePhase::Tare ? QCoreApplication::translate("OutageText", "The device is back: taring again.")
                                      : QCoreApplication::translate("OutageText", "The device is back: running the "
                                                                                  "interrupted test again.");
}

}  // namespace finlab::ui
