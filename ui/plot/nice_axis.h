#pragma once
// A value axis on round numbers whose zero tick reads "0.00" (at the axis' decimals), never "-0.00".

class QValueAxis;

namespace finlab::ui {

// QValueAxis::applyNiceNumbers() from `ticks` ticks (five by default, so a range across zero has
// one at zero, and the ticks depend on the range only), then the range's lower end moved up by a few units in the last
// place when a tick would otherwise fall a rounding error below zero: Qt Charts places tick i at
// min + i·(max − min)/(ticks − 1), which for a range like [−0.1, 0.5] gives −1.4e-17 for the
// zero tick, and printf formats that as "-0.00". The move is far below a pixel.
void applyNiceTicks(QValueAxis* axis, int ticks = 5);

// The ticks to start applyNiceTicks from on an axis `pixels` long: five, fewer on a short plot,
// where Qt Charts would hide every other label of five (seven once rounded), zero's among them.
int niceTicksFor(double pixels);

// Ticks on round numbers (1, 2 or 5 times a power of ten, about `ticks` of them) at the
// multiples of their step, the axis' range left as it is: for an axis that scrolls (time) or
// that shows set bounds (a plan's a and f), where rounding the range out would not do. The
// labels get the decimals the step needs.
void applyRoundStepTicks(QValueAxis* axis, double ticks = 5.0);

// The value of tick `i` exactly as Qt Charts computes it for fixed ticks (for the above and for
// tests).
double fixedTickValue(double min, double max, int ticks, int i);

}  // namespace finlab::ui
