#include "devices/stream_clock.h"

#include <cmath>

namespace finlab {

std::uint64_t StreamClock::onFrame(double arrival_s)
{
    ++frames_;
    if (!anchored_) {
        slot_ = started_ ? slot_ + 1 : 0;
        started_ = anchored_ = true;
        anchor_s_ = arrival_s;
        anchor_slot_ = slot_;
        window_start_s_ = arrival_s;
        window_frames_ = 1;
        return slot_;
    }
    std::uint64_t slot = slot_ + 1;
    const double expected = anchor_s_ + static_cast<double>(slot - anchor_slot_) * period_;
    const double lateness = arrival_s - expected;
    if (lateness < 0.0) {
        anchor_s_ += lateness;  // earlier than the schedule: the schedule was late
    } else if (lateness > tolerance_) {
        const auto missed = static_cast<std::uint64_t>(std::floor((lateness - tolerance_) / period_)) + 1;
        gaps_ += missed;
        slot += missed;
    } else {
        anchor_s_ += 0.01 * lateness;  // drift of the sensor's clock against ours
    }
    slot_ = slot;

    ++window_frames_;
    const double span = arrival_s - window_start_s_;
    if (span >= 1.0) {
        rate_ = static_cast<double>(window_frames_ - 1) / span;
        window_start_s_ = arrival_s;
        window_frames_ = 1;
    }
    return slot_;
}

}  // namespace finlab
