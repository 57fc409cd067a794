#include "plot/nice_axis.h"

#include <QFontMetricsF>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace finlab::ui {

double fixedTickValue(double min, double max, int ticks, int i)
{
    return min + (i * (max - min) / (ticks - 1));  // the expression of Qt Charts' axis labels
}

double dynamicTickValue(double min, double anchor, double interval, int i)
{
    // Qt Charts' walk: the first tick at or above min, from the anchor, then one interval at a time.
    double value = anchor - std::floor((anchor - min) / interval) * interval;
    for (int k = 0; k < i; ++k)
        value += interval;
    return value;
}

void applyRoundStepTicks(QValueAxis* axis, double ticks)
{
    const double min = axis->min(), max = axis->max();
    const double raw_step = (max - min) / ticks;
    if (!(raw_step > 0.0) || !std::isfinite(raw_step))
        return;
    const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
    const double q = raw_step / decade;
    const double step = decade * (q < 1.5 ? 1.0 : q < 3.5 ? 2.0 : q < 7.5 ? 5.0 : 10.0);
    // Anchored at zero; where Qt's walk would reach zero a rounding error below it, the anchor is
    // moved up by that error (doubling, a few times at most) until the zero tick is +0 or above.
    double anchor = 0.0;
    for (int attempt = 0; attempt < 64 && min < 0.0 && max > 0.0; ++attempt) {
        double below_zero = 0.0;
        for (int i = 0;; ++i) {
            const double v = dynamicTickValue(min, anchor, step, i);
            if (v > max)
                break;
            if (std::abs(v) < 1e-9 * step && std::signbit(v))
                below_zero = v;
        }
        if (below_zero == 0.0)
            break;
        anchor += -below_zero * std::ldexp(1.0, attempt);
    }
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(anchor);
    axis->setTickInterval(step);
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

namespace {
// What Qt's rounding makes of `axis`' range from `ticks_from` ticks, on an axis of no chart.
void roundOnTheSide(const QValueAxis* axis, int ticks_from, QValueAxis* rounding)
{
    rounding->setRange(axis->min(), axis->max());
    rounding->setTickCount(ticks_from);
    rounding->applyNiceNumbers();
}
}  // namespace

int niceTicksFitting(const QValueAxis* axis, double pixels)
{
    // A label's height and Qt's padding around it (measured: labels of the default font show from
    // about 23 px apart, and are elided at 19).
    const double room = QFontMetricsF(axis->labelsFont()).height() + 8.0;
    // From five, Qt's rounding gives nine ticks at most (the range rounded up by 2.5 at most,
    // the step down by 1.5): a plot that tall needs no trial, which spares a live plot's refresh
    // the axes made for it.
    if (pixels / 8.0 >= room)
        return 5;
    for (int from = 5; from > 2; --from) {
        QValueAxis rounding;
        roundOnTheSide(axis, from, &rounding);
        if (pixels / (rounding.tickCount() - 1) >= room)
            return from;
    }
    return 2;
}

void applyNiceTicks(QValueAxis* axis, int ticks_from)
{
    // applyNiceNumbers() starts from the axis' tick count, which its last call changed: from the
    // same count each time, the ticks depend on the range alone (a plot redrawn thirty times a
    // second keeps them). From the count the last call left, [-7, 47] became -10, 10, 30, 50.
    // Rounded on an axis of no chart, and only the result set on the shown one, its count before
    // its range: a shown axis told a count after its range (or the starting count first) was
    // seen drawn with the count before (three ticks on a short plot whose axis held five).
    QValueAxis rounding;
    roundOnTheSide(axis, ticks_from, &rounding);
    const int ticks = rounding.tickCount();
    double min = rounding.min();
    const double max = rounding.max();
    axis->setTickCount(ticks);
    axis->setRange(min, max);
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
