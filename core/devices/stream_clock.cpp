#include "devices/stream_clock.h"

#include <algorithm>
#include <cmath>

namespace finlab {

std::uint64_t StreamClock::onFrames(double arrival_s, std::uint64_t count)
{
    if (count == 0)
        return slot_ + 1;
    frames_ += count;
    if (!anchored_) {
        std::uint64_t first = 0;
        if (started_) {
            // After an outage: as many slots on from the last frame as periods have passed
            // since it was due on the schedule (its arrival may have been held up), at least
            // one per frame of this chunk.
            const double last_due_s = anchor_s_ + static_cast<double>(slot_ - anchor_slot_) * period_;
            const double periods = std::round((arrival_s - last_due_s) / period_);
            const auto passed = periods > static_cast<double>(count) ? static_cast<std::uint64_t>(periods) : count;
            outage_slots_ += passed - count;
            first = slot_ + 1 + (passed - count);
        }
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
        suspect_ = 0;
    } else if (lateness > tolerance_) {
        const auto missed = static_cast<std::uint64_t>(std::floor((lateness - tolerance_) / period_)) + 1;
        if (suspect_ == 0) {
            suspect_ = missed;  // late once: a hold-up if the next read catches up
        } else {
            const std::uint64_t lost = std::min(suspect_, missed);  // still behind: the slots are gone
            gaps_ += lost;
            last += lost;
            suspect_ = missed - lost;
        }
    } else {
        anchor_s_ += 0.01 * lateness;  // drift of the sensor's clock against ours
        suspect_ = 0;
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
