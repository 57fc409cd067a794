// Limits, the FT300 encoding, tare, force mapping and the pipeline.
#include <QtTest>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "rig/force_mapping.h"
#include "rig/per_sample_loop.h"
#include "rig/pipeline.h"
#include "rig/rig_limits.h"
#include "rig/rig_spec.h"
#include "rig/wrench_encoding.h"

using namespace finlab;

namespace {

// What a stream brings the averager: flapping at changing frequencies, stalls, repeated, earlier
// and NaN times, jumps of more than a cycle, a stop, phases below zero (edges exactly on a sample:
// tst_signal).
std::vector<Sample> awkwardStream()
{
    std::mt19937_64 rng(11);
    auto uniform = [&rng] { return (rng() >> 11) * 0x1.0p-53; };
    std::vector<Sample> samples;
    double t = 0.0, phase = -2.5, f = 0.5;
    for (int k = 0; k < 60000; ++k) {
        const double r = uniform();
        double dt = 0.01;
        if (r < 0.002)
            dt = 0.0;
        else if (r < 0.003)
            dt = -0.004;
        else if (r < 0.0035)
            dt = 1.7;
        if (k > 20000 && uniform() < 0.001)
            f = uniform() < 0.2 ? 0.0 : 0.3 + 3.0 * uniform();
        t += dt;
        if (dt > 0.0)
            phase += f * dt;
        Sample s;
        s.t_s = uniform() < 0.0005 ? std::nan("") : t;
        s.phase_cycles = phase;
        for (int c = 0; c < 6; ++c)
            s.wrench[c] = std::sin(0.37 * k + c) * (c < 3 ? 3.0 : 0.3) + 0.2 * uniform();
        samples.push_back(s);
    }
    return samples;
}

// Every output of the pipeline for the stream, inlined into each caller below as the
// acquisition loop inlines it.
[[gnu::always_inline]] inline std::vector<double> processAll(const std::vector<Sample>& samples)
{
    TareOffsets tare;
    tare.offset = {0.31, -0.27, -2.2, 0.013, -0.021, 0.004};
    tare.valid = true;
    AcquisitionPipeline pipeline({}, tare);
    std::vector<double> out;
    out.reserve(4 * samples.size());
    ProcessedSample p;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        if (k == 40000)
            pipeline.resetAverages();
        pipeline.process(samples[k], &p);
        out.insert(out.end(), {p.forward_N, p.lateral_N, p.forward_cycle_N, p.lateral_cycle_N});
    }
    return out;
}

std::vector<double> processAllForAnyX86() { return processAll(awkwardStream()); }
#ifdef FINLAB_PER_SAMPLE_WIDE_TARGET
[[gnu::target(FINLAB_PER_SAMPLE_WIDE_TARGET)]] std::vector<double> processAllWide() { return processAll(awkwardStream()); }
#endif

}  // namespace

class TestRigCore : public QObject {
    Q_OBJECT
private slots:
    void limitsKeepThePaperBestRegimeInside()
    {
        RigLimits l;
        const double f = 0.2 * 7;  // a sweep's 1.4 Hz, built in 0.2 Hz steps
        QVERIFY(60.0 * f > 84.0);  // the double-rounding trap the tolerance is for
        QVERIFY(l.allows({60.0, 0.0, f}));
        QVERIFY(l.allows({60.0, 0.0, 1.4}));
        QVERIFY(l.allows({40.0, 20.0, 2.1}));
        QVERIFY(l.allows({0.0, 0.0, 0.0}));  // centred
        QVERIFY(!l.allows({60.0, 0.0, 1.41}));
        QVERIFY(l.check({60.0, 0.0, 1.41}).contains("a * f"));
        QVERIFY(l.check({90.0, 0.0, 0.5}).contains("a = 90"));
        QVERIFY(l.check({45.0, 20.0, 1.0}).contains("a <= 60 - |b| = 40"));
        QVERIFY(l.check({20.0, 21.0, 1.0}).contains("|b| <= 20"));
        QVERIFY(l.check({20.0, 0.0, 0.0}).contains("f = 0"));
        QVERIFY(l.check({20.0, 0.0, -1.0}).contains("f = -1"));
        QVERIFY(!l.check({NAN, 0.0, 1.0}).isEmpty());
        QCOMPARE(l.maxAmplitude(10.0, 2.0), 42.0);
        QCOMPARE(l.maxAmplitude(10.0, 1.0), 50.0);
        l.speed_limit_deg_hz = 82.0;  // the paper's own figure is a setting
        QVERIFY(!l.allows({60.0, 0.0, 1.4}));
    }

    void encodingRoundsToTheSensorCountsAndSaturates()
    {
        const RawWrench raw = encodeWrench({1.234, -0.005, 400.0, 0.0126, -0.0004, -40.0});
        QCOMPARE(raw[0], std::int16_t(123));
        QCOMPARE(raw[1], std::int16_t(-1));  // -0.5 count rounds away from zero
        QCOMPARE(raw[2], std::int16_t(32767));
        QCOMPARE(raw[3], std::int16_t(13));
        QCOMPARE(raw[4], std::int16_t(0));
        QCOMPARE(raw[5], std::int16_t(-32768));
        const Wrench back = decodeWrench(raw);
        QCOMPARE(back[0], 1.23);
        QCOMPARE(back[3], 0.013);
        QCOMPARE(back[2], 327.67);
        // Fx = 200.00 N is 0x4E20: the value that looks like a stream header.
        QCOMPARE(encodeWrench({200.0, 0, 0, 0, 0, 0})[0], std::int16_t(0x4E20));
    }

    void tareSubtractsTheStillTailMean()
    {
        TareEstimator t;
        t.add({1.0, 2.0, -10.0, 0.1, 0.2, 0.3});
        t.add({3.0, 2.0, -12.0, 0.3, 0.2, 0.1});
        const TareOffsets o = t.result();
        QVERIFY(o.valid);
        const Wrench w = o.apply({2.0, 2.0, -11.0, 0.2, 0.2, 0.2});
        for (double v : w)
            QVERIFY(std::abs(v) < 1e-12);
        QVERIFY(!TareEstimator().result().valid);
        QCOMPARE(TareOffsets{}.apply({1, 2, 3, 4, 5, 6})[5], 6.0);  // no tare: unchanged
    }

    void torqueMappingDividesByTheBarLength()
    {
        // Forward 0.5 N and lateral -0.2 N at the end of a 0.15 m bar hanging below the sensor.
        const double L = 0.15;
        const Wrench w{0.5, -0.2, 0.0, L * -0.2, -L * 0.5, 0.0};
        ForceMapping m;
        m.bar_length_m = L;
        QVERIFY(std::abs(m.forward(w) - 0.5) < 1e-12);
        QVERIFY(std::abs(m.lateral(w) + 0.2) < 1e-12);
        m.bar_length_m = 0.30;  // a wrong bar length halves the force: the setting matters
        QVERIFY(std::abs(m.forward(w) - 0.25) < 1e-12);
        m.source = ForceMapping::Source::Force;
        const Wrench coarse{0.7, 0.1, 0, 9, 9, 9};
        QCOMPARE(m.forward(coarse), 0.7);
        QCOMPARE(m.lateral(coarse), 0.1);
        ForceMapping::Source s;
        QVERIFY(ForceMapping::parseSource("force", &s) && s == ForceMapping::Source::Force);
        QVERIFY(!ForceMapping::parseSource("torques", &s));
    }

    void pipelineTaresMapsAndAverages()
    {
        TareOffsets tare;
        tare.offset = {0, 0, 0, 0.01, -0.02, 0};
        tare.valid = true;
        ForceMapping m;
        m.bar_length_m = 0.1;
        AcquisitionPipeline p(m, tare);
        ProcessedSample last;
        for (int k = 0; k < 200; ++k) {
            Sample s;
            s.t_s = k * 0.01;
            s.phase_cycles = 2.0 * s.t_s;  // 2 Hz
            const double forward = 0.3 + 0.1 * std::sin(4 * M_PI * s.t_s);
            s.wrench = {0, 0, 0, 0.01, -0.02 - 0.1 * forward, 0};
            last = p.process(s);
            if (k < 50)
                QVERIFY(std::isnan(last.forward_cycle_N));
            QVERIFY(std::abs(last.forward_N - forward) < 1e-12);
            QVERIFY(std::abs(last.lateral_N) < 1e-12);
        }
        QVERIFY(std::abs(last.forward_cycle_N - 0.3) < 1e-3);
        QVERIFY(std::abs(last.lateral_cycle_N) < 1e-12);
    }

    void pipelineForcesEqualTheMappingOfTheTaredWrenchToTheBit()
    {
        // The pipeline folds tare and mapping into one multiplier per channel; recordings and
        // analyses that recompute a force from the raw wrench must find the same number.
        TareOffsets tare;
        tare.offset = {0.31, -0.27, -2.2, 0.013, -0.021, 0.004};
        tare.valid = true;
        for (ForceMapping::Source source : {ForceMapping::Source::Torque, ForceMapping::Source::Force}) {
            for (double bar : {0.15, 0.1, 0.37}) {
                ForceMapping m;
                m.source = source;
                m.bar_length_m = bar;
                AcquisitionPipeline untared(m), tared(m, tare), tared_later(m);
                tared_later.setTare(tare);
                for (int k = 0; k < 500; ++k) {
                    Sample s;
                    s.t_s = k * 0.01;
                    s.phase_cycles = 1.4 * s.t_s;
                    for (int c = 0; c < 6; ++c)
                        s.wrench[c] = std::sin(0.37 * k + c) * (c < 3 ? 3.0 : 0.3) - 0.05 * c;
                    const ProcessedSample a = untared.process(s), b = tared.process(s), c = tared_later.process(s);
                    // ==, not QCOMPARE: QCOMPARE on doubles forgives the last bits.
                    QVERIFY(a.forward_N == m.forward(s.wrench));
                    QVERIFY(a.lateral_N == m.lateral(s.wrench));
                    QVERIFY(b.forward_N == m.forward(tare.apply(s.wrench)));
                    QVERIFY(b.lateral_N == m.lateral(tare.apply(s.wrench)));
                    QVERIFY(c.forward_N == b.forward_N && c.lateral_N == b.lateral_N);
                    QVERIFY(b.raw.wrench == s.wrench);  // the raw wrench is kept untared
                }
            }
        }
    }

    void bothCompiledCopiesOfThePipelineGiveTheSameNumbers()
    {
        // The acquisition loop runs the copy compiled for FINLAB_PER_SAMPLE_WIDE_TARGET where the
        // processor has it (rig/per_sample_loop.h); a recording must not depend on the machine.
#ifndef FINLAB_PER_SAMPLE_WIDE_TARGET
        QSKIP("the acquisition loop is compiled once for this compiler and processor");
#else
        if (!__builtin_cpu_supports(FINLAB_PER_SAMPLE_WIDE_TARGET))
            QSKIP("this processor runs only the baseline copy");
        const std::vector<double> baseline = processAllForAnyX86(), wide = processAllWide();
        QCOMPARE(wide.size(), baseline.size());
        std::size_t means = 0;
        for (std::size_t i = 2; i < baseline.size(); i += 4)
            means += !std::isnan(baseline[i]);
        QVERIFY2(means > 40000, qPrintable(QString::number(means)));  // the averager did average
        // Bit for bit (NaN included): memcmp, not ==.
        for (std::size_t i = 0; i < baseline.size(); ++i)
            if (std::memcmp(&wide[i], &baseline[i], sizeof(double)) != 0)
                QFAIL(qPrintable(QString("sample %1, output %2: %3 against %4")
                                     .arg(i / 4)
                                     .arg(i % 4)
                                     .arg(wide[i], 0, 'g', 17)
                                     .arg(baseline[i], 0, 'g', 17)));
#endif
    }

    void rigSpecParsesSimAndHardware()
    {
        RigSpec s;
        QVERIFY(RigSpec::parse("sim", &s).isEmpty() && s.simulated);
        QVERIFY(RigSpec::parse("ft300:/dev/ttyUSB0,servo:/dev/ttyACM0,ur5:10.0.0.2:30002", &s).isEmpty());
        QVERIFY(!s.simulated);
        QCOMPARE(s.ft300_port, QString("/dev/ttyUSB0"));
        QCOMPARE(s.servo_port, QString("/dev/ttyACM0"));
        QCOMPARE(s.ur5_host, QString("10.0.0.2"));
        QCOMPARE(s.ur5_port, quint16(30002));
        QVERIFY(RigSpec::parse("servo:/dev/ttyACM0", &s).contains("ft300"));
        QVERIFY(RigSpec::parse("ft300:/dev/x,laser:1", &s).contains("laser"));
        QVERIFY(RigSpec::parse("ft300", &s).contains("DEVICE:ADDRESS"));
    }
};

QTEST_APPLESS_MAIN(TestRigCore)
#include "tst_rig_core.moc"
