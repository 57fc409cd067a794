#pragma once
// Slot timing of a 100 Hz sensor stream from frame arrival times: the 10 ms slot each frame
// belongs to, the slots that stayed empty (gaps) and the frame rate over the last second.
//
// Frames come in chunks (one read of the port). The chunk's last frame is the freshest, so it
// alone is held against the schedule: a reader that was held up for 100 ms gets ten frames at
// once and no gap. The schedule is anchored on the earliest arrivals seen (a frame can be
// delayed by the USB adapter's buffering, never sent early) and relaxes slowly towards late
// ones, so the sensor's clock drift does not pile up as gaps. A last frame later than
// `tolerance` past its slot is suspect: if the next read is still behind, the slots were lost
// (and the slot numbers skip them from there); if it catches up, the sender or the reader was
// only held up. The tolerance must cover the adapter's buffering jitter.
#include <cstdint>

namespace finlab {

class StreamClock {
public:
    explicit StreamClock(double period_s = 0.01, double tolerance_s = 0.007)
        : period_(period_s), tolerance_(tolerance_s) {}

    void setTolerance(double tolerance_s) { tolerance_ = tolerance_s; }
    // `count` frames read together at `arrival_s` (monotonic seconds): returns the slot of the
    // first; the others follow it slot by slot.
    std::uint64_t onFrames(double arrival_s, std::uint64_t count);
    std::uint64_t onFrame(double arrival_s) { return onFrames(arrival_s, 1); }
    // Forget the schedule (after a reconnect). The next frames take the slots their arrival
    // implies, counted from the time the last frame before the outage was due, so sample times
    // show how long it lasted; those slots count as outage slots, not gaps. Counters stay.
    void restart() { anchored_ = false; suspect_ = 0; }

    std::uint64_t gaps() const { return gaps_; }
    std::uint64_t outageSlots() const { return outage_slots_; }
    std::uint64_t frames() const { return frames_; }
    double period() const { return period_; }
    // Frames per second over the last completed window of about one second; 0 before.
    double framesPerSecond() const { return rate_; }

private:
    double period_;
    double tolerance_;
    bool anchored_ = false;
    bool started_ = false;
    double anchor_s_ = 0.0;      // time of slot `anchor_slot_` on the schedule
    std::uint64_t anchor_slot_ = 0;
    std::uint64_t slot_ = 0;     // slot of the last frame
    std::uint64_t gaps_ = 0;
    std::uint64_t outage_slots_ = 0;
    std::uint64_t suspect_ = 0;  // slots the last read seemed to miss, not yet counted
    std::uint64_t frames_ = 0;
    double window_start_s_ = 0.0;
    std::uint64_t window_frames_ = 0;
    double rate_ = 0.0;
};

}  // namespace finlab
