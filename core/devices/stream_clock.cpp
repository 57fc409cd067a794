#include "devices/stream_clock.h"

#include <cmath>

namespace finlab {

std::uint64_t StreamClock::onFrames(double arrival_s, std::uint64_t count)
{
    if (count == 0)
        return slot_ + 1;
    frames_ += count;
    if (!anchored_) {
        const std::uint64_t first = started_ ? slot_ + 1 : 0;
        slot_ = first + count - 1;
        started_ = anchored_ = true;
        anchor_s_ = arrival_s;
        anchor_slot_ = slot_;
        window_start_s_ = arrival_s;
        window_frames_ = 0;
        return first;
    }
    std::uint64_t last = slot_ + count;
    const double expected = anchor_s_ + static_cast<double>(last - anchor_slot_) * period_;
    const double lateness = arrival_s - expected;
    if (lateness < 0.0) {
        anchor_s_ += lateness;  // earlier than the schedule: the schedule was late
    } else if (lateness > tolerance_) {
        const auto missed = static_cast<std::uint64_t>(std::floor((lateness - tolerance_) / period_)) + 1;
        gaps_ += missed;
        last += missed;
    } else {
        anchor_s_ += 0.01 * lateness;  // drift of the sensor's clock against ours
    }
    slot_ = last;

    window_frames_ += count;
    const double span = arrival_s - window_start_s_;
    if (span >= 1.0) {
        rate_ = static_cast<double>(window_frames_) / span;
        window_start_s_ = arrival_s;
        window_frames_ = 0;
    }
    return last - count + 1;
}

}  // namespace finlab
