#include "plot/nice_axis.h"

#include <QValueAxis>
#include <cmath>

namespace finlab::ui {

double fixedTickValue(double min, double max, int ticks, int i)
{
    return min + (i * (max - min) / (ticks - 1));  // the expression of Qt Charts' axis labels
}

void applyNiceTicks(QValueAxis* axis)
{
    // applyNiceNumbers() starts from the axis' tick count, which its last call changed: from the
    // same five each time, the ticks depend on the range alone (a plot redrawn thirty times a
    // second keeps them), and a range across zero has a tick at zero. From the count the last
    // call left, [-7, 47] became -10, 10, 30, 50.
    axis->setTickCount(5);
    axis->applyNiceNumbers();
    const int ticks = axis->tickCount();
    double min = axis->min();
    const double max = axis->max();
    if (ticks < 2 || !(min < 0.0 && max > 0.0))
        return;
    const double spacing = (max - min) / (ticks - 1);
    for (int i = 1; i + 1 < ticks; ++i) {
        double value = fixedTickValue(min, max, ticks, i);
        if (std::abs(value) > 1e-9 * spacing)
            continue;
        // The zero tick: nudge min up, one unit in the last place at a time, until it is +0 or
        // above (a couple of steps; bounded so a pathological range cannot loop).
        for (int step = 0; step < 64 && std::signbit(value); ++step) {
            min = std::nextafter(min, 0.0);
            value = fixedTickValue(min, max, ticks, i);
        }
        axis->setMin(min);
        return;
    }
}

}  // namespace finlab::ui
