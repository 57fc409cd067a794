// The FT300 driver against a simulated sensor on a pseudo-terminal, byte for byte: what the
// driver hands out must be exactly the good frames the sensor sent, in order, and its counters
// must be what the bytes on the wire imply.
#include <QtTest>
#include <chrono>
#include <thread>

#include "devices/ft300_sensor.h"
#include "fake_ft300.h"
#include "support/eventually.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
Ft300Config configFor(const FakeFt300& fake)
{
    Ft300Config c;
    c.port = fake.portPath();
    c.retry_every_ms = 200;
    // Generous on a loaded machine: a test thread stalled for 200 ms must not look like a
    // pulled cable. The vanishing-sensor test sets the real 200 ms.
    c.lost_after_ms = 1000;
    return c;
}

// Takes frames until `count` arrived (or the stream stops for 5 s).
std::vector<Ft300Frame> takeFrames(Ft300Sensor& s, std::size_t count, QString* error)
{
    std::vector<Ft300Frame> got;
    while (got.size() < count && s.take(got, 5000, error)) {
    }
    return got;
}

// The frames the driver handed out are exactly those sent whole, in order ("" if so).
QString differenceFrom(const std::vector<Ft300Frame>& got, const std::vector<RawWrench>& sent)
{
    if (got.size() != sent.size())
        return QString("%1 frames handed out, %2 sent whole").arg(got.size()).arg(sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i)
        if (got[i].raw != sent[i])
            return QString("frame %1 differs").arg(i);
    return {};
}

// Every stream byte the fake wrote, parsed in one piece: the counters the driver must report.
Ft300ParserCounters parsedInOnePiece(const FakeFt300& fake, std::vector<RawWrench>* frames)
{
    Ft300FrameParser reference;
    const QByteArray wire = fake.streamBytes();
    reference.feed(reinterpret_cast<const std::uint8_t*>(wire.constData()), static_cast<std::size_t>(wire.size()), *frames);
    return reference.counters();
}

}  // namespace

class TestFt300Driver : public QObject {
    Q_OBJECT
private slots:
    void probeReadsTheIdentity()
    {
        FakeFt300 fake;
        QString e;
        QVERIFY2(fake.open(&e), qPrintable(e));
        Ft300Sensor sensor(configFor(fake));
        Ft300Info info;
        QVERIFY2(sensor.probe(&info, &e), qPrintable(e));
        QCOMPARE(info.firmware, QStringLiteral("FTS-3.0.2"));
        QCOMPARE(info.serial, QStringLiteral("FTS-1234"));
        QCOMPARE(info.production_year, 2019);
        QCOMPARE(fake.streamStarts(), 0);
        QCOMPARE(fake.jams(), 0);
    }

    void nothingAnsweringIsAClearError()
    {
        FakeFt300 fake;
        QString e;
        QVERIFY(fake.open(&e));
        fake.vanish();
        Ft300Sensor sensor(configFor(fake));
        Ft300Info info;
        QVERIFY(!sensor.probe(&info, &e));
        QVERIFY2(e.contains("no FT300 answers on " + fake.portPath()), qPrintable(e));
        Ft300Config missing;
        missing.port = "/dev/finlab-no-such-port";
        Ft300Sensor none(missing);
        QVERIFY(!none.probe(&info, &e));
        QVERIFY2(e.contains("cannot open /dev/finlab-no-such-port"), qPrintable(e));
    }

    void faultyStreamYieldsExactlyTheGoodFrames()
    {
        FakeFt300Options o;
        o.fault_every = 5;  // corrupted CRC, garbage, split frame, 20 4E in payload, in turn
        o.frame_limit = 120;
        FakeFt300 fake(o);
        QString e;
        QVERIFY2(fake.open(&e), qPrintable(e));
        Ft300Sensor sensor(configFor(fake));
        QVERIFY2(sensor.start(&e), qPrintable(e));
        const std::vector<Ft300Frame> got = takeFrames(sensor, 120, &e);
        const StreamHealth h = sensor.health();  // every byte sent so far has been parsed
        sensor.stop();

        const std::vector<RawWrench> sent = fake.goodFrames();
        QCOMPARE(sent.size(), std::size_t(120));
        const QString difference = differenceFrom(got, sent);
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
        QCOMPARE(fake.faultsSent(), quint64(23));
        int with_header_in_payload = 0;
        for (const Ft300Frame& f : got)
            with_header_in_payload += f.raw[0] == 0x4E20;
        QCOMPARE(with_header_in_payload, 5);  // faults 4, 8, ..., 20 of 23 (every fourth)

        // The driver's counters are those of the bytes on the wire, parsed in one piece.
        std::vector<RawWrench> frames;
        const Ft300ParserCounters reference = parsedInOnePiece(fake, &frames);
        QVERIFY(frames == sent);
        QCOMPARE(h.frames, reference.frames);
        QCOMPARE(h.crc_errors, reference.crc_errors);
        QCOMPARE(h.resyncs, reference.resyncs);
        QVERIFY(h.crc_errors >= 6 + 12);  // 6 corrupted frames, 6 garbage runs with 2 false headers each
        QVERIFY(h.connected);
        QVERIFY(h.warning.isEmpty());  // a pty has no latency timer
        // Slots increase with the frames; t = slot * 10 ms.
        for (std::size_t i = 1; i < got.size(); ++i)
            QVERIFY(got[i].slot > got[i - 1].slot);
        QCOMPARE(fake.jams(), 1);  // stop() ended the stream with the 0xFF jam
        QVERIFY(!fake.streaming());
    }

    void stallsAndDroppedBytesAreCountedAndNoGoodFrameIsLost()
    {
        FakeFt300Options o;
        o.fault_every = 10;  // at good frames 10, 20, ..., 90: a stall, dropped bytes, in turn
        o.faults = {StreamFault::Stall, StreamFault::DropBytes};
        o.stall_ms = 100;
        o.frame_limit = 100;
        FakeFt300 fake(o);
        QString e;
        QVERIFY2(fake.open(&e), qPrintable(e));
        Ft300Sensor sensor(configFor(fake));
        QVERIFY2(sensor.start(&e), qPrintable(e));
        const std::vector<Ft300Frame> got = takeFrames(sensor, 100, &e);
        const StreamHealth h = sensor.health();
        sensor.stop();

        // Every good frame, in order, none twice; the torn ones are not among them.
        const std::vector<RawWrench> sent = fake.goodFrames();
        QCOMPARE(sent.size(), std::size_t(100));
        const QString difference = differenceFrom(got, sent);
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
        QCOMPARE(fake.faultsSent(), quint64(9));  // 5 stalls, 4 torn frames

        // Stalls: counted, and short of a loss (the stream was never given up).
        QVERIFY2(h.stalls >= 5, qPrintable(QString("%1 stalls").arg(h.stalls)));
        QCOMPARE(h.sensor_losses, quint64(0));
        QVERIFY(h.connected);
        int long_pauses = 0;  // a frame read more than 50 ms after the one before it
        for (std::size_t i = 1; i < got.size(); ++i)
            long_pauses += got[i].arrival_s - got[i - 1].arrival_s > 0.05;
        QVERIFY2(long_pauses >= 5, qPrintable(QString::number(long_pauses)));

        // Dropped bytes: each torn frame's slot is missing (counted as a gap, the slots after it
        // skip it) and its 13 bytes were skipped to find the next frame.
        QVERIFY2(h.gaps >= 4, qPrintable(QString("%1 gaps").arg(h.gaps)));
        QVERIFY(got.back().slot - got.front().slot >= got.size() - 1 + 4);
        QCOMPARE(fake.streamBytes().size(), qsizetype(100 * 16 + 4 * 13));
        std::vector<RawWrench> frames;
        const Ft300ParserCounters reference = parsedInOnePiece(fake, &frames);
        QVERIFY(frames == sent);
        QCOMPARE(h.resyncs, reference.resyncs);
        QVERIFY(h.resyncs >= 4 * 13);
    }

    void sensorLeftStreamingIsStoppedFirst()
    {
        FakeFt300Options o;
        o.start_streaming = true;
        FakeFt300 fake(o);
        QString e;
        QVERIFY2(fake.open(&e), qPrintable(e));
        QVERIFY(eventually([&] { return fake.goodFrameCount() > 3; }));
        Ft300Sensor sensor(configFor(fake));
        QVERIFY2(sensor.start(&e), qPrintable(e));
        // Stopped before anything else (a second jam is allowed: on a loaded machine the fake may
        // still be draining its last frame when the driver listens again)...
        QVERIFY(fake.jams() >= 1);
        // ...then identified and started once (the fake counts the start on its own thread).
        QVERIFY(eventually([&] { return fake.streamStarts() >= 1; }));
        QCOMPARE(fake.streamStarts(), 1);
        QCOMPARE(sensor.info().firmware, QStringLiteral("FTS-3.0.2"));
        const std::uint64_t first_after_start = fake.goodFrameCount();
        const std::vector<Ft300Frame> got = takeFrames(sensor, 30, &e);
        QCOMPARE(got.size(), std::size_t(30));
        // What arrives is a contiguous run of the sensor's frames (none from the old stream).
        const std::vector<RawWrench> sent = fake.goodFrames();
        auto it = std::find(sent.begin(), sent.end(), got[0].raw);
        QVERIFY(it != sent.end());
        const std::size_t k0 = static_cast<std::size_t>(it - sent.begin());
        for (std::size_t i = 0; i < got.size(); ++i) {
            const auto at = std::find(sent.begin(), sent.end(), got[i].raw);
            QVERIFY2(got[i].raw == sent[k0 + i],
                     qPrintable(QString("frame %1 is sent frame %2, expected %3 (restart at %4 of %5 sent)")
                                    .arg(i).arg(at == sent.end() ? -1 : at - sent.begin()).arg(k0 + i)
                                    .arg(first_after_start).arg(sent.size()) + QString(", %1 reconnects").arg(sensor.reconnects())));
        }
        sensor.stop();
    }

    void vanishingSensorIsReportedAndReconnects()
    {
        FakeFt300 fake;
        QString e;
        QVERIFY2(fake.open(&e), qPrintable(e));
        Ft300Config c = configFor(fake);
        c.lost_after_ms = 200;
        Ft300Sensor sensor(c);
        QVERIFY2(sensor.start(&e), qPrintable(e));
        QCOMPARE(takeFrames(sensor, 10, &e).size(), std::size_t(10));
        fake.vanish();
        std::vector<Ft300Frame> rest;
        while (sensor.take(rest, 5000, &e)) {
        }
        QVERIFY2(e.contains("lost") && e.contains("no frame for 200 ms"), qPrintable(e));
        QVERIFY(!sensor.health().connected);
        QVERIFY(!sensor.health().warning.isEmpty());
        // Re-plugged: the driver finds it again without a restart and the stream resumes.
        fake.reappear();
        const std::vector<Ft300Frame> after = takeFrames(sensor, 10, &e);
        QVERIFY2(after.size() == 10, qPrintable(e));
        QVERIFY(sensor.health().connected);
        QVERIFY(sensor.reconnects() >= 1);
        QCOMPARE(fake.streamStarts(), 1 + int(sensor.reconnects()));
        const std::vector<RawWrench> sent = fake.goodFrames();
        QVERIFY(std::find(sent.begin(), sent.end(), after.back().raw) != sent.end());
        sensor.stop();
    }
};

QTEST_GUILESS_MAIN(TestFt300Driver)
#include "tst_ft300_driver.moc"
