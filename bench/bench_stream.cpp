// pipeline_realtime_factor: FT300 stream bytes -> frames (CRC, resync) -> decode -> tare and
// mapping -> cycle means, on one core, against the sensor's own 100 samples per second.
#include <cmath>
#include <numbers>

#include "bench_metric.h"
#include "devices/ft300_frame_parser.h"
#include "rig/pipeline.h"

namespace finlab::bench {

std::vector<Metric> streamMetrics(const BenchOptions& o)
{
    // 60 s of frames at 1.4 Hz flapping, replayed with shifted times: the figure is the cost of
    // the path, not of reading a huge buffer from memory.
    const int frames_per_block = 6000;
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < frames_per_block; ++k) {
        const double ph = 2 * std::numbers::pi * 1.4 * k * 0.01;
        const Wrench w{0.5, 0.3 * std::sin(ph), -2.0, 0.045 * std::sin(ph), -0.075 - 0.03 * std::cos(2 * ph), 0.01};
        const std::vector<std::uint8_t> frame = encodeFt300Frame(encodeWrench(w));
        bytes.insert(bytes.end(), frame.begin(), frame.end());
    }
    const int repeats = o.quick ? 2 : 200;
    const std::size_t chunk = 64;  // what one read() of a serial port typically hands over
    std::uint64_t samples = 0;
    const double seconds = secondsOf([&] {
        Ft300FrameParser parser;
        AcquisitionPipeline pipeline;
        std::vector<RawWrench> frames;
        double acc = 0;
        std::uint64_t k = 0;
        for (int r = 0; r < repeats; ++r)
            for (std::size_t pos = 0; pos < bytes.size(); pos += chunk) {
                frames.clear();
                parser.feed(bytes.data() + pos, std::min(chunk, bytes.size() - pos), frames);
                for (const RawWrench& raw : frames) {
                    Sample s;
                    s.t_s = k * 0.01;
                    s.phase_cycles = 1.4 * s.t_s;
                    s.waveform = {60, 0, 1.4};
                    s.wrench = decodeWrench(raw);
                    const ProcessedSample p = pipeline.process(s);
                    acc += std::isnan(p.forward_cycle_N) ? 0.0 : p.forward_cycle_N;
                    ++k;
                }
            }
        samples = k;
        keep(acc);
    });
    Metric m;
    m.name = "pipeline_realtime_factor";
    m.value = samples / seconds;
    m.baseline = 100.0;
    m.ratio = m.value / m.baseline;
    m.target = 100000;
    m.unit = "samples/s";
    m.note = "stream bytes in 64-byte reads -> Ft300FrameParser -> decode -> AcquisitionPipeline";
    return {m};
}

}  // namespace finlab::bench
