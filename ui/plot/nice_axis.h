#pragma once
// A value axis on round numbers whose zero tick reads "0.00" (at the axis' decimals), never "-0.00".

class QValueAxis;

namespace finlab::ui {

// QValueAxis::applyNiceNumbers() from `ticks_from` ticks (five by default; the same count every
// time, so the ticks depend on the range only), then the range's lower end moved up by a few
// units in the last place when a tick would otherwise fall a rounding error below zero: Qt Charts places tick i at
// min + i·(max − min)/(ticks − 1), which for a range like [−0.1, 0.5] gives −1.4e-17 for the
// zero tick, and printf formats that as "-0.00". The move is far below a pixel.
void applyNiceTicks(QValueAxis* axis, int ticks_from = 5);

// The ticks to start applyNiceTicks from on `axis` (its range set), shown `pixels` long: the
// most, five at most, whose rounded ticks leave room for a label between each, since Qt Charts
// elides a label that would touch the next ("…"). A short plot gets fewer, and its zero label.
int niceTicksFitting(const QValueAxis* axis, double pixels);

// Ticks on round numbers (1, 2 or 5 times a power of ten, about `ticks` of them) at the
// multiples of their step, the axis' range left as it is: for an axis that scrolls (time) or
// that shows set bounds (a plan's a and f), where rounding the range out would not do. The
// labels get the decimals the step needs, and the zero tick is never "-0.0" (dynamicTickValue).
void applyRoundStepTicks(QValueAxis* axis, double ticks = 5.0);

// The value of dynamic tick `i` exactly as Qt Charts computes it: the first tick from the
// anchor, then the interval added once per tick, so a zero tick can come out a rounding error
// below zero (for [-0.35, 0.35] in steps of 0.1, -2.8e-17).
double dynamicTickValue(double min, double anchor, double interval, int i);

// The value of tick `i` exactly as Qt Charts computes it for fixed ticks (for the above and for
// tests).
double fixedTickValue(double min, double max, int ticks, int i);

}  // namespace finlab::ui
