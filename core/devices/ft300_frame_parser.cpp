#include "devices/ft300_frame_parser.h"

#include "devices/crc16_modbus.h"

namespace finlab {

std::vector<std::uint8_t> encodeFt300Frame(const RawWrench& raw)
{
    std::vector<std::uint8_t> f(kFt300FrameSize);
    f[0] = kFt300Header0;
    f[1] = kFt300Header1;
    for (int i = 0; i < 6; ++i) {
        const auto v = static_cast<std::uint16_t>(raw[i]);
        f[2 + 2 * i] = static_cast<std::uint8_t>(v & 0xFF);
        f[3 + 2 * i] = static_cast<std::uint8_t>(v >> 8);
    }
    const std::uint16_t crc = crc16Modbus(f.data(), 14);
    f[14] = static_cast<std::uint8_t>(crc & 0xFF);
    f[15] = static_cast<std::uint8_t>(crc >> 8);
    return f;
}

void Ft300FrameParser::reset()
{
    buffer_.clear();
    start_ = 0;
}

void Ft300FrameParser::feed(const std::uint8_t* data, std::size_t size, std::vector<RawWrench>& out)
{
    buffer_.insert(buffer_.end(), data, data + size);
    for (;;) {
        const std::size_t left = buffer_.size() - start_;
        const std::uint8_t* p = buffer_.data() + start_;
        if (left == 0)
            break;
        if (p[0] != kFt300Header0 || (left >= 2 && p[1] != kFt300Header1)) {
            ++start_;
            ++counters_.resyncs;
            continue;
        }
        if (left < kFt300FrameSize)
            break;  // a header (or its first byte) with the rest still on the wire
        const std::uint16_t crc = static_cast<std::uint16_t>(p[14] | (p[15] << 8));
        if (crc16Modbus(p, 14) != crc) {
            ++counters_.crc_errors;
            ++start_;
            ++counters_.resyncs;
            continue;
        }
        RawWrench raw;
        for (int i = 0; i < 6; ++i)
            raw[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(p[2 + 2 * i] | (p[3 + 2 * i] << 8)));
        out.push_back(raw);
        ++counters_.frames;
        start_ += kFt300FrameSize;
    }
    // Compact once the consumed prefix dominates: amortised O(1) per byte.
    if (start_ > 4096 || start_ == buffer_.size()) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
        start_ = 0;
    }
}

}  // namespace finlab
