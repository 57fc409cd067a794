#pragma once
// The FT300 stream frame parser, free of I/O so it can be fed any byte sequence (tests, fuzzing).
// A frame is 16 bytes: 0x20 0x4E, Fx Fy Fz Mx My Mz as int16 little-endian, CRC-16/MODBUS over
// the first 14 bytes, low byte first. 0x20 0x4E also occurs inside payloads (Fx = 200.00 N), so a
// header counts only when its CRC matches; on a mismatch the parser advances by one byte.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rig/wrench_encoding.h"

namespace finlab {

constexpr std::size_t kFt300FrameSize = 16;
constexpr std::uint8_t kFt300Header0 = 0x20;
constexpr std::uint8_t kFt300Header1 = 0x4E;

// The 16 bytes of a frame carrying `raw` (what the sensor sends).
std::vector<std::uint8_t> encodeFt300Frame(const RawWrench& raw);

struct Ft300ParserCounters {
    std::uint64_t frames = 0;      // frames whose CRC matched
    std::uint64_t crc_errors = 0;  // headers followed by a CRC mismatch
    std::uint64_t resyncs = 0;     // bytes skipped while looking for a frame
};

class Ft300FrameParser {
public:
    // Appends every complete, CRC-checked frame found in the bytes so far to `out`. Bytes of an
    // incomplete frame are kept for the next call.
    void feed(const std::uint8_t* data, std::size_t size, std::vector<RawWrench>& out);
    void reset();  // forget buffered bytes (after a reconnect); counters stay

    const Ft300ParserCounters& counters() const { return counters_; }
    std::size_t buffered() const { return buffer_.size() - start_; }

private:
    std::vector<std::uint8_t> buffer_;
    std::size_t start_ = 0;
    Ft300ParserCounters counters_;
};

}  // namespace finlab
