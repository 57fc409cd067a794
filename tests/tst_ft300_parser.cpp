// The FT300 stream parser, the stream clock and the small protocol helpers, without any I/O.
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "devices/crc16_modbus.h"
#include "devices/ft300_frame_parser.h"
#include "devices/ft300_sensor.h"
#include "devices/serial_port.h"
#include "devices/stream_clock.h"

using namespace finlab;

namespace {
std::vector<std::uint8_t> bytes(const char* hex)
{
    const QByteArray b = QByteArray::fromHex(hex);
    return {b.begin(), b.end()};
}
void append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& what) { to.insert(to.end(), what.begin(), what.end()); }
}  // namespace

class TestFt300Parser : public QObject {
    Q_OBJECT
private slots:
    void crcMatchesTheManualsExample()
    {
        // RIG.md: reading Fx is `09 03 00 B4 00 01 C5 64`; the start request ends in CD CA.
        auto read = bytes("090300B40001");
        QCOMPARE(crc16Modbus(read.data(), read.size()), std::uint16_t(0x64C5));
        auto start = bytes("0910019A0001020200");
        QCOMPARE(crc16Modbus(start.data(), start.size()), std::uint16_t(0xCACD));
    }

    void encodesHeaderLittleEndianAndCrc()
    {
        const auto f = encodeFt300Frame({20000, -1, 0, 1, 2, 3});
        QCOMPARE(f.size(), std::size_t(16));
        QCOMPARE(f[0], std::uint8_t(0x20));
        QCOMPARE(f[1], std::uint8_t(0x4E));
        QCOMPARE(f[2], std::uint8_t(0x20));  // 20000 = 0x4E20, low byte first
        QCOMPARE(f[3], std::uint8_t(0x4E));
        QCOMPARE(f[4], std::uint8_t(0xFF));
        QCOMPARE(f[5], std::uint8_t(0xFF));
        const std::uint16_t crc = crc16Modbus(f.data(), 14);
        QCOMPARE(f[14], std::uint8_t(crc & 0xFF));
        QCOMPARE(f[15], std::uint8_t(crc >> 8));
    }

    void decodesWithTheRegisterScaling()
    {
        Ft300FrameParser p;
        std::vector<RawWrench> out;
        const auto f = encodeFt300Frame({12345, -200, 5, -30000, 1, 29999});
        p.feed(f.data(), f.size(), out);
        QCOMPARE(out.size(), std::size_t(1));
        const Wrench w = decodeWrench(out[0]);
        QCOMPARE(w[Fx], 123.45);
        QCOMPARE(w[Fy], -2.0);
        QCOMPARE(w[Mx], -30.0);
        QCOMPARE(w[Mz], 29.999);
    }

    void byteByByteEqualsOneChunk()
    {
        std::vector<std::uint8_t> stream;
        for (int k = 0; k < 20; ++k)
            append(stream, encodeFt300Frame({std::int16_t(k), std::int16_t(-k), 0, 0, 0, std::int16_t(k * 3)}));
        Ft300FrameParser whole, split;
        std::vector<RawWrench> a, b;
        whole.feed(stream.data(), stream.size(), a);
        for (std::uint8_t byte : stream)
            split.feed(&byte, 1, b);
        QCOMPARE(a.size(), std::size_t(20));
        QVERIFY(a == b);
        QCOMPARE(split.counters().frames, quint64(20));
        QCOMPARE(split.counters().resyncs, quint64(0));
        QCOMPARE(split.buffered(), std::size_t(0));
    }

    void corruptedCrcIsRejectedAndTheNextFrameFound()
    {
        auto bad = encodeFt300Frame({1, 2, 3, 4, 5, 6});
        bad[15] ^= 0x01;
        std::vector<std::uint8_t> stream = bad;
        append(stream, encodeFt300Frame({7, 8, 9, 10, 11, 12}));
        Ft300FrameParser p;
        std::vector<RawWrench> out;
        p.feed(stream.data(), stream.size(), out);
        QCOMPARE(out.size(), std::size_t(1));
        QCOMPARE(out[0], (RawWrench{7, 8, 9, 10, 11, 12}));
        QCOMPARE(p.counters().crc_errors, quint64(1));
        QCOMPARE(p.counters().resyncs, quint64(16));  // the whole bad frame skipped byte by byte
    }

    void headerInsidePayloadDoesNotMisalign()
    {
        // Fx = 200.00 N puts 20 4E at bytes 2..3; Mx = 20.000 N*m at 8..9. Starting the parse one
        // byte into a frame must resync onto the real frames, never accept a shifted one.
        std::vector<std::uint8_t> stream;
        for (int k = 0; k < 5; ++k)
            append(stream, encodeFt300Frame({0x4E20, std::int16_t(k), 0, 0x4E20, 0, 0}));
        Ft300FrameParser p;
        std::vector<RawWrench> out;
        p.feed(stream.data() + 2, stream.size() - 2, out);  // starts at the payload's 20 4E
        QCOMPARE(out.size(), std::size_t(4));
        for (int k = 0; k < 4; ++k)
            QCOMPARE(out[k], (RawWrench{0x4E20, std::int16_t(k + 1), 0, 0x4E20, 0, 0}));
        QVERIFY(p.counters().crc_errors >= 1);
        QCOMPARE(p.counters().resyncs, quint64(14));
    }

    void garbageBetweenFramesIsSkipped()
    {
        std::vector<std::uint8_t> stream = encodeFt300Frame({1, 1, 1, 1, 1, 1});
        append(stream, bytes("0013204E07204E2099"));
        append(stream, encodeFt300Frame({2, 2, 2, 2, 2, 2}));
        append(stream, bytes("20"));  // a lone header byte at the end waits for more
        Ft300FrameParser p;
        std::vector<RawWrench> out;
        p.feed(stream.data(), stream.size(), out);
        QCOMPARE(out.size(), std::size_t(2));
        QCOMPARE(out[1], (RawWrench{2, 2, 2, 2, 2, 2}));
        QCOMPARE(p.counters().resyncs, quint64(9));
        QCOMPARE(p.counters().crc_errors, quint64(2));  // the two false headers in the garbage
        QCOMPARE(p.buffered(), std::size_t(1));
    }

    void randomGarbageAndChunkingLoseNoFrame()
    {
        // 2000 frames (every tenth with Fx = 200.00 N), 0..24 random bytes before each, fed in
        // random chunks of 1..40 bytes: every frame comes out, in order.
        std::mt19937 rng(12345);
        std::uniform_int_distribution<int> byte(0, 255), gap(0, 24), chunk(1, 40), value(-30000, 30000);
        std::vector<std::uint8_t> stream;
        std::vector<RawWrench> sent;
        for (int k = 0; k < 2000; ++k) {
            for (int g = gap(rng); g > 0; --g)
                stream.push_back(static_cast<std::uint8_t>(g % 5 == 1 ? 0x20 : g % 5 == 0 ? 0x4E : byte(rng)));
            RawWrench r;
            for (auto& v : r)
                v = static_cast<std::int16_t>(value(rng));
            if (k % 10 == 0)
                r[0] = 0x4E20;
            sent.push_back(r);
            append(stream, encodeFt300Frame(r));
        }
        Ft300FrameParser p;
        std::vector<RawWrench> got;
        for (std::size_t at = 0; at < stream.size();) {
            const std::size_t n = std::min<std::size_t>(chunk(rng), stream.size() - at);
            p.feed(stream.data() + at, n, got);
            at += n;
        }
        QCOMPARE(got.size(), sent.size());
        QVERIFY(got == sent);
        QCOMPARE(p.counters().frames, quint64(2000));
        QCOMPARE(p.counters().resyncs + 16 * 2000, quint64(stream.size()));  // every garbage byte skipped
        QVERIFY(p.counters().crc_errors > 500);  // the garbage is full of false headers
    }

    void streamClockCountsMissingSlots()
    {
        StreamClock c(0.01, 0.007);
        double t = 100.0;
        for (int k = 0; k < 10; ++k)
            QCOMPARE(c.onFrame(t + k * 0.01 + (k % 2) * 0.003), quint64(k));  // 3 ms jitter: no gap
        QCOMPARE(c.gaps(), quint64(0));
        QCOMPARE(c.onFrame(t + 12 * 0.01), quint64(10));  // slots 10 and 11 missing: suspect
        QCOMPARE(c.gaps(), quint64(0));
        QCOMPARE(c.onFrame(t + 13 * 0.01), quint64(13));  // still behind: counted
        QCOMPARE(c.gaps(), quint64(2));
        QCOMPARE(c.onFrame(t + 14 * 0.01), quint64(14));
        // A sender held up for 15 ms that then catches up has lost nothing.
        QCOMPARE(c.onFrame(t + 15 * 0.01 + 0.015), quint64(15));
        QCOMPARE(c.onFrame(t + 15 * 0.01 + 0.016), quint64(16));
        QCOMPARE(c.onFrame(t + 17 * 0.01), quint64(17));
        QCOMPARE(c.gaps(), quint64(2));
        // Bursts (frames held back by the adapter, then delivered together) are not gaps when the
        // tolerance covers the adapter's latency.
        StreamClock burst(0.01, 0.021);
        for (int k = 0; k < 200; ++k)
            burst.onFrame(t + (k / 2 * 2 + 1) * 0.01 + 0.001);
        QCOMPARE(burst.gaps(), quint64(0));
        QVERIFY(std::abs(burst.framesPerSecond() - 100.0) < 2.0);
        // A reader held up for 100 ms reads ten frames at once: not a gap. A chunk short of the
        // frames its arrival time implies is.
        StreamClock held(0.01, 0.007);
        QCOMPARE(held.onFrames(t, 1), quint64(0));
        QCOMPARE(held.onFrames(t + 0.01, 1), quint64(1));
        QCOMPARE(held.onFrames(t + 0.11, 10), quint64(2));
        QCOMPARE(held.gaps(), quint64(0));
        QCOMPARE(held.onFrames(t + 0.12, 1), quint64(12));
        QCOMPARE(held.onFrames(t + 0.22, 7), quint64(13));  // 3 of 10 missing...
        QCOMPARE(held.gaps(), quint64(0));
        QCOMPARE(held.onFrames(t + 0.23, 1), quint64(23));  // ...and they do not come
        QCOMPARE(held.gaps(), quint64(3));
        // After a restart (a reconnect) the slots skip the time the outage lasted, counted from
        // the last frame before it (slot 17 at t + 0.17): the slots between are outage slots,
        // not gaps, and the schedule starts over from there.
        c.restart();
        QCOMPARE(c.onFrame(t + 50.0), quint64(5000));
        QCOMPARE(c.gaps(), quint64(2));
        QCOMPARE(c.outageSlots(), quint64(4982));
        QCOMPARE(c.onFrame(t + 50.01), quint64(5001));
        QCOMPARE(c.onFrames(t + 50.05, 4), quint64(5002));  // a held-up read, not a gap
        QCOMPARE(c.gaps(), quint64(2));
        // A reconnect quicker than the frames it brings: every frame still gets its own slot.
        c.restart();
        QCOMPARE(c.onFrames(t + 50.06, 3), quint64(5006));
        QCOMPARE(c.outageSlots(), quint64(4982));
    }

    void identityStrings()
    {
        const std::uint16_t fw[3] = {('F' << 8) | 'T', ('S' << 8) | 3, (0 << 8) | 2};
        QCOMPARE(ft300FirmwareString(fw), QStringLiteral("FTS-3.0.2"));
        const std::uint16_t serial[4] = {('F' << 8) | 'T', ('S' << 8), 42, 0};
        QCOMPARE(ft300SerialString(serial), QStringLiteral("FTS-0042"));
        const std::uint16_t big[4] = {('A' << 8) | 'B', ('C' << 8), 0x0001, 0x0002};
        QCOMPARE(ft300SerialString(big), QStringLiteral("ABC-131073"));
        const std::uint16_t none[4] = {('F' << 8) | 'T', ('S' << 8), 0, 0};
        QVERIFY(ft300SerialString(none).isEmpty());
    }

    void latencyTimerWarning()
    {
        QTemporaryDir sys;
        QDir(sys.path()).mkpath("ttyUSB3");
        QFile f(sys.filePath("ttyUSB3/latency_timer"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("16\n");
        f.close();
        int ms = 0;
        const QString w = usbLatencyWarning("/dev/ttyUSB3", &ms, sys.path());
        QCOMPARE(ms, 16);
        QVERIFY2(w.contains("16 ms") && w.contains("62 frames/s") && w.contains("ttyUSB3"), qPrintable(w));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("1\n");
        f.close();
        QVERIFY(usbLatencyWarning("/dev/ttyUSB3", &ms, sys.path()).isEmpty());
        QCOMPARE(ms, 1);
        QVERIFY(usbLatencyWarning("/dev/pts/3", &ms, sys.path()).isEmpty());
        QCOMPARE(ms, -1);
    }
};

QTEST_GUILESS_MAIN(TestFt300Parser)
#include "tst_ft300_parser.moc"
