#include "plot/nice_axis.h"

#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace finlab::ui {

double fixedTickValue(double min, double max, int ticks, int i)
{
    return min + (i * (max - min) / (ticks - 1));  // the expression of Qt Charts' axis labels
}

void applyRoundStepTicks(QValueAxis* axis, double ticks)
{
    const double raw_step = (axis->max() - axis->min()) / ticks;
    if (!(raw_step > 0.0) || !std::isfinite(raw_step))
        return;
    const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
    const double q = raw_step / decade;
    const double step = decade * (q < 1.5 ? 1.0 : q < 3.5 ? 2.0 : q < 7.5 ? 5.0 : 10.0);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

int niceTicksFor(double pixels)
{
    // About 40 px per tick asked for: the rounding can add up to two, and Qt hides a label that
    // would touch the one before it (about 15 px of text).
    return std::clamp(static_cast<int>(pixels / 40.0) + 1, 3, 5);
}

void applyNiceTicks(QValueAxis* axis, int ticks_from)
{
    // applyNiceNumbers() starts from the axis' tick count, which its last call changed: from the
    // same five each time, the ticks depend on the range alone (a plot redrawn thirty times a
    // second keeps them), and a range across zero has a tick at zero. From the count the last
    // call left, [-7, 47] became -10, 10, 30, 50.
    // Rounded on an axis of no chart, and the result handed to the shown one in one step: told
    // the starting count first, a shown axis could be drawn with it (three ticks on a short plot
    // whose axis then held four).
    QValueAxis rounding;
    rounding.setRange(axis->min(), axis->max());
    rounding.setTickCount(ticks_from);
    rounding.applyNiceNumbers();
    const int ticks = rounding.tickCount();
    double min = rounding.min();
    const double max = rounding.max();
    axis->setRange(min, max);
    axis->setTickCount(ticks);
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
