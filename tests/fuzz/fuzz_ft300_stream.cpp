// The FT300 stream frame parser on arbitrary bytes, fed in arbitrary chunks. Invariants: every
// frame it accepts is a CRC-valid frame that occurs in the input, in order and without overlap;
// every byte is accounted for (16 per frame, one per resync, or still buffered); how the bytes are
// split into reads changes nothing.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "devices/crc16_modbus.h"
#include "devices/ft300_frame_parser.h"

using finlab::Ft300FrameParser;
using finlab::RawWrench;

namespace {

void require(bool ok)
{
    if (!ok)
        std::abort();
}

void checkAccounting(const Ft300FrameParser& p, std::size_t fed)
{
    const auto& c = p.counters();
    require(c.frames * finlab::kFt300FrameSize + c.resyncs + p.buffered() == fed);
    require(c.crc_errors <= c.resyncs);
    require(p.buffered() < finlab::kFt300FrameSize);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // The first byte chooses the chunk sizes (1..16) of the second feeding.
    const std::size_t chunk_seed = size > 0 ? data[0] : 0;
    const std::uint8_t* bytes = size > 0 ? data + 1 : data;
    const std::size_t n = size > 0 ? size - 1 : 0;

    Ft300FrameParser whole;
    std::vector<RawWrench> frames;
    whole.feed(bytes, n, frames);
    checkAccounting(whole, n);
    require(frames.size() == whole.counters().frames);

    const std::uint8_t* from = bytes;
    const std::uint8_t* end = bytes + n;
    for (const RawWrench& raw : frames) {
        const std::vector<std::uint8_t> f = finlab::encodeFt300Frame(raw);
        require(f.size() == finlab::kFt300FrameSize);
        require(finlab::crc16Modbus(f.data(), 14) == static_cast<std::uint16_t>(f[14] | (f[15] << 8)));
        const std::uint8_t* at = std::search(from, end, f.begin(), f.end());
        require(at != end);
        from = at + f.size();
    }

    Ft300FrameParser chunked;
    std::vector<RawWrench> chunked_frames;
    std::size_t fed = 0, k = chunk_seed;
    while (fed < n) {
        const std::size_t step = std::min<std::size_t>(1 + (k % 16), n - fed);
        chunked.feed(bytes + fed, step, chunked_frames);
        fed += step;
        k = k * 31 + 7;
        checkAccounting(chunked, fed);
    }
    require(chunked_frames == frames);
    require(chunked.counters().crc_errors == whole.counters().crc_errors);
    require(chunked.counters().resyncs == whole.counters().resyncs);

    // After a reset the parser starts clean: the same bytes give the same frames again.
    chunked.reset();
    require(chunked.buffered() == 0);
    std::vector<RawWrench> again;
    chunked.feed(bytes, n, again);
    require(again == frames);
    return 0;
}
