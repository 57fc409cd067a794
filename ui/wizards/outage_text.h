#pragma once
// What an experiment's run page says while the rig waits for a lost device (the job rides the
// outage out) and when the device is back, in the tare or in a sweep's test. One wording for the
// sweep and the profile pages.
#include <QString>

namespace finlab::ui {

enum class OutagePhase { Tare, Test };

QString outageLostText(const QString& why, OutagePhase phase);
QString outageBackText(OutagePhase phase);

}  // namespace finlab::ui
