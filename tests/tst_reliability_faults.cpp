// Fault injection on the sensor stream: a sweep whose samples travel as FT300 stream frames
// (the sensor's fixed-point encoding and CRC) through a byte stream that corrupts a chosen share
// of its bytes, parsed back by the devices' frame parser, all in virtual time. A frame the
// parser rejects is a lost 10 ms slot, as on the hardware rig (HardwareRig skips missing slots);
// the sweep must still measure every test once, with the results of a clean run within noise.
// The same stream can also have its cable pulled at random times and plugged back in.
#include <QTest>
#include <cmath>
#include <limits>
#include <set>
#include <random>

#include "devices/ft300_frame_parser.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_runner.h"
#include "experiments/test_design.h"
#include "rig/acquisition.h"
#include "rig/pipeline.h"
#include "rig/sim/sim_rig.h"
#include "rig/wrench_encoding.h"

using namespace finlab;

namespace {

// Random cable pulls: the stream stops mid-frame at exponentially spaced times, for a while.
struct CablePulls {
    double mean_interval_s = 0.0;  // 0: never
    double min_out_s = 0.5, max_out_s = 8.0;
    double not_before_s = 5.0;  // the tare is left alone
    quint64 seed = 1;
};

// SimRig behind a corrupting FT300 byte stream. Commands go straight to the simulator (the servo
// link is not under test here); each simulated sample is sent as one 16-byte frame, each byte
// corrupted (one random bit flipped) with probability `byte_error_rate`. A sample comes out when
// the parser completes a frame with the bytes of its slot, carrying the decoded wrench.
//
// A pulled cable behaves as HardwareRig with its FT300 driver does: nothing arrives (the frame
// in flight is torn); 200 ms later the loss is noticed, the read fails with the tail centred and
// the parser reset; while the cable is out every read fails after its timeout (in tank time: the
// simulated tank runs on); once it is back, frames flow again.
class CorruptedStreamRig final : public Rig {
public:
    CorruptedStreamRig(SimRigConfig config, double byte_error_rate, quint64 seed, CablePulls pulls = {})
        : sim_(config), rate_(byte_error_rate), rng_(seed), pulls_(pulls), pull_rng_(pulls.seed)
    {
        next_pull_s_ = nextPullAfter(pulls.not_before_s);
    }

    QString kind() const override { return sim_.kind(); }
    QString description() const override { return sim_.description() + " behind a corrupting FT300 stream"; }
    QJsonObject metadata() const override { return sim_.metadata(); }
    RigLimits limits() const override { return sim_.limits(); }
    double sampleRateHz() const override { return sim_.sampleRateHz(); }
    bool open(QString* error) override { return sim_.open(error); }
    void close() override { sim_.close(); }
    bool setWaveform(const TailWaveform& w, QString* error) override
    {
        if (out_)
            ++commands_while_out_;  // flapping a tail nobody observes
        return sim_.setWaveform(w, error);
    }
    void centre() override { sim_.centre(); }
    void beginTest(quint64 index) override { sim_.beginTest(index); }
    StreamHealth health() const override
    {
        StreamHealth h = sim_.health();
        h.frames = parser_.counters().frames;
        h.crc_errors = parser_.counters().crc_errors;
        h.resyncs = parser_.counters().resyncs;
        h.gaps = lost_;
        h.connected = h.connected && !out_;
        h.sensor_losses = losses_;
        return h;
    }

    bool read(std::vector<Sample>& out, int timeout_ms, QString* error) override
    {
        if (out_) {
            const double until = now_s_ + timeout_ms / 1000.0;
            while (out_ && now_s_ < until) {
                sent_.clear();
                if (!sim_.read(sent_, timeout_ms, error))
                    return false;
                now_s_ = sent_.back().t_s;
                if (now_s_ >= back_at_s_) {
                    out_ = pulled_ = false;
                    ++reconnects_;
                }
            }
            if (out_) {
                if (error) *error = QStringLiteral("FT300: no frame in %1 ms (not connected; retrying)").arg(timeout_ms);
                return false;
            }
        }
        sent_.clear();
        if (!sim_.read(sent_, timeout_ms, error))
            return false;
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::uniform_int_distribution<int> bit(0, 7);
        for (const Sample& s : sent_) {
            now_s_ = s.t_s;
            std::vector<std::uint8_t> bytes = encodeFt300Frame(encodeWrench(s.wrench));
            if (!pulled_ && s.t_s >= next_pull_s_) {
                pulled_ = true;
                pulled_at_s_ = s.t_s;
                std::uniform_real_distribution<double> out_for(pulls_.min_out_s, pulls_.max_out_s);
                back_at_s_ = s.t_s + out_for(pull_rng_);
                next_pull_s_ = nextPullAfter(back_at_s_);
                ++pulls_done_;
                frames_.clear();
                parser_.feed(bytes.data(), std::uniform_int_distribution<std::size_t>(1, 15)(pull_rng_), frames_);
                torn_frames_ += frames_.empty() ? 1 : 0;
            }
            if (pulled_) {
                if (s.t_s - pulled_at_s_ < 0.2)
                    continue;  // not noticed yet: the samples simply do not arrive
                out_ = true;
                ++losses_;
                parser_.reset();
                sim_.centre();  // as HardwareRig does in the read that notices the loss
                if (error) *error = QStringLiteral("FT300 lost: no frame for 200 ms; reconnecting");
                return false;
            }
            for (std::uint8_t& b : bytes)
                if (u(rng_) < rate_) {
                    b ^= static_cast<std::uint8_t>(1u << bit(rng_));
                    ++corrupted_bytes_;
                }
            frames_.clear();
            parser_.feed(bytes.data(), bytes.size(), frames_);
            if (frames_.empty()) {
                ++lost_;
                continue;
            }
            // Normally one frame; a corrupted header can hold back the previous slot's frame
            // until this one's bytes arrive. The newest one is this slot's.
            Sample r = s;
            r.wrench = decodeWrench(frames_.back());
            if (frames_.back() != encodeWrench(s.wrench))
                ++wrong_;  // a corrupted frame the CRC let through, or another slot's
            out.push_back(r);
            ++delivered_;
        }
        return true;
    }

    std::uint64_t corruptedBytes() const { return corrupted_bytes_; }
    std::uint64_t lost() const { return lost_; }
    std::uint64_t delivered() const { return delivered_; }
    std::uint64_t wrong() const { return wrong_; }
    std::uint64_t pulls() const { return pulls_done_; }
    std::uint64_t losses() const { return losses_; }
    std::uint64_t reconnects() const { return reconnects_; }
    std::uint64_t tornFrames() const { return torn_frames_; }
    std::uint64_t commandsWhileOut() const { return commands_while_out_; }
    const Ft300ParserCounters& counters() const { return parser_.counters(); }

private:
    SimRig sim_;
    double rate_;
    std::mt19937_64 rng_;
    Ft300FrameParser parser_;
    std::vector<Sample> sent_;
    std::vector<RawWrench> frames_;
    std::uint64_t corrupted_bytes_ = 0, lost_ = 0, delivered_ = 0, wrong_ = 0;

    double nextPullAfter(double t)
    {
        if (pulls_.mean_interval_s <= 0.0)
            return std::numeric_limits<double>::infinity();
        return t + std::exponential_distribution<double>(1.0 / pulls_.mean_interval_s)(pull_rng_);
    }
    CablePulls pulls_;
    std::mt19937_64 pull_rng_;
    double next_pull_s_ = 0.0, pulled_at_s_ = 0.0, back_at_s_ = 0.0, now_s_ = 0.0;
    bool pulled_ = false;  // the cable is out
    bool out_ = false;     // ... and the loss has been noticed
    std::uint64_t pulls_done_ = 0, losses_ = 0, reconnects_ = 0, torn_frames_ = 0, commands_while_out_ = 0;
};

// Over half an hour of tank time: 5 offsets x 9 amplitudes x 7 frequencies (less the points
// beyond a + |b| <= 60 deg).
SweepPlan faultPlan()
{
    SweepPlan plan;
    plan.name = "faults";
    plan.a = {10.0, 50.0, 5.0};
    plan.b = {-20.0, 20.0, 10.0};
    plan.f = {0.4, 1.6, 0.2};
    plan.cycles_per_test = 5;
    plan.settling_cycles = 2;
    return plan;
}

struct Run {
    std::vector<TestResult> results;
    std::uint64_t corrupted = 0, lost = 0, delivered = 0, wrong = 0;
    Ft300ParserCounters counters;
    double tank_s = 0.0;
    std::uint64_t pulls = 0, losses = 0, reconnects = 0, torn = 0, commands_while_out = 0;
    quint64 interruptions = 0, outages = 0;
    double end_s = 0.0;  // tank time at the end of the run
};

// The fault plan's runner on the simulated rig (seed 7) behind a corrupting stream, once open()
// has opened the rig and tared it: where every case here starts.
struct FaultySweep {
    CorruptedStreamRig rig;
    AcquisitionPipeline pipeline;
    AcquisitionLoop loop{rig, pipeline};
    const SweepPlan plan = faultPlan();
    const std::unique_ptr<TestDesign> design = makeDesign(plan);
    std::unique_ptr<SweepRunner> runner;

    FaultySweep(double byte_error_rate, CablePulls pulls) : rig(seed7(), byte_error_rate, 99, pulls) {}
    static SimRigConfig seed7()
    {
        SimRigConfig config;
        config.seed = 7;
        return config;
    }
    bool open(QString* error)
    {
        if (!rig.open(error) || !loop.tare(2.0, error))
            return false;
        runner = std::make_unique<SweepRunner>(rig, plan, *design);
        return true;
    }
};

Run runSweep(double byte_error_rate, CablePulls pulls = {})
{
    FaultySweep sweep(byte_error_rate, pulls);
    QString error;
    if (!sweep.open(&error))
        qFatal("open/tare: %s", qPrintable(error));
    CorruptedStreamRig& rig = sweep.rig;
    SweepRunner& runner = *sweep.runner;
    AcquisitionLoop& loop = sweep.loop;
    if (!runner.run(loop, &error))
        qFatal("sweep: %s", qPrintable(error));
    Run r;
    r.results = runner.results();
    r.corrupted = rig.corruptedBytes();
    r.lost = rig.lost();
    r.delivered = rig.delivered();
    r.wrong = rig.wrong();
    r.counters = rig.counters();
    for (const TestResult& t : r.results)
        r.tank_s += t.duration_s;
    r.pulls = rig.pulls();
    r.losses = rig.losses();
    r.reconnects = rig.reconnects();
    r.torn = rig.tornFrames();
    r.commands_while_out = rig.commandsWhileOut();
    r.interruptions = runner.interruptions();
    r.outages = loop.outages();
    r.end_s = loop.last().raw.t_s;
    return r;
}

// Every test of the clean run once in the faulty one, in the same order (none lost, none
// repeated), each within noise of the clean result: the standard error of a mean over the test's
// samples, both runs. Fewer samples each, as frames were lost, but not a quarter fewer.
void compareWithCleanRun(const std::vector<TestResult>& clean, const std::vector<TestResult>& faulty)
{
    QCOMPARE(faulty.size(), clean.size());
    std::set<quint64> seen;
    double worst_sigma = 0.0;
    for (std::size_t i = 0; i < clean.size(); ++i) {
        const TestResult& c = clean[i];
        const TestResult& n = faulty[i];
        QVERIFY(seen.insert(n.index).second);
        QCOMPARE(n.index, quint64(i));
        QCOMPARE(n.waveform, c.waveform);
        QCOMPARE(n.cycles, c.cycles);
        QVERIFY(n.samples < c.samples && n.samples > 0.75 * c.samples);
        const double se = std::max(c.forward_sd_N, 0.05) / std::sqrt(static_cast<double>(n.samples));
        const double sigma = std::abs(n.forward_N - c.forward_N) / se;
        worst_sigma = std::max(worst_sigma, sigma);
        QVERIFY2(sigma < 4.0, qPrintable(QStringLiteral("test %1: forward %2 vs clean %3 N (%4 standard errors)")
                                             .arg(i).arg(n.forward_N).arg(c.forward_N).arg(sigma)));
        const double se_lat = std::max(c.lateral_sd_N, 0.05) / std::sqrt(static_cast<double>(n.samples));
        QVERIFY(std::abs(n.lateral_N - c.lateral_N) < 4.0 * se_lat);
    }
    qInfo("largest forward difference: %.2f standard errors", worst_sigma);
}

}  // namespace

class TestReliabilityFaults : public QObject {
    Q_OBJECT

private slots:
    void aSweepUnderOnePercentByteCorruptionMatchesACleanRun()
    {
        const Run clean = runSweep(0.0);
        const Run noisy = runSweep(0.01);
        qInfo("clean: %zu tests, %.0f s of tank time, %llu frames, %llu CRC errors", clean.results.size(), clean.tank_s,
              static_cast<unsigned long long>(clean.counters.frames),
              static_cast<unsigned long long>(clean.counters.crc_errors));
        qInfo("1 %% corruption: %llu bytes corrupted, %llu frames delivered, %llu slots lost (%.1f %%), "
              "%llu CRC errors, %llu bytes skipped to resync",
              static_cast<unsigned long long>(noisy.corrupted), static_cast<unsigned long long>(noisy.delivered),
              static_cast<unsigned long long>(noisy.lost), 100.0 * noisy.lost / (noisy.lost + noisy.delivered),
              static_cast<unsigned long long>(noisy.counters.crc_errors),
              static_cast<unsigned long long>(noisy.counters.resyncs));

        QCOMPARE(clean.lost, quint64(0));
        QCOMPARE(clean.counters.crc_errors, quint64(0));
        QVERIFY(clean.tank_s > 1800.0);
        // 1 % of 16 bytes: some 15 % of the frames are hit; the CRC catches them all.
        QVERIFY(noisy.corrupted > 0.008 * 16 * (noisy.lost + noisy.delivered));
        QVERIFY(noisy.lost > 0.10 * (noisy.lost + noisy.delivered) && noisy.lost < 0.20 * (noisy.lost + noisy.delivered));
        QVERIFY(noisy.counters.crc_errors > 0);
        // Every frame delivered carries its own slot's wrench: the CRC let no corrupted one through.
        QCOMPARE(noisy.wrong, quint64(0));
        QCOMPARE(clean.wrong, quint64(0));

        compareWithCleanRun(clean.results, noisy.results);
    }

    void aSweepUnderCorruptionAndCablePullsMatchesACleanRun()
    {
        const Run clean = runSweep(0.0);
        CablePulls pulls;
        pulls.mean_interval_s = 90.0;
        pulls.seed = 2024;
        const Run faulty = runSweep(0.01, pulls);
        qInfo("1 %% corruption and cable pulls: %llu pulls (%llu torn frames), %llu noticed, %llu reconnects, "
              "%llu interruptions ridden out; %.0f s of tank time against %.0f s clean",
              static_cast<unsigned long long>(faulty.pulls), static_cast<unsigned long long>(faulty.torn),
              static_cast<unsigned long long>(faulty.losses), static_cast<unsigned long long>(faulty.reconnects),
              static_cast<unsigned long long>(faulty.interruptions), faulty.end_s, clean.end_s);

        QVERIFY(clean.tank_s > 1800.0);
        // About one pull every 90 s over some 45 min: a couple of dozen, every one noticed,
        // ridden out and reconnected; the tail was never commanded while the sensor was out.
        QVERIFY2(faulty.pulls >= 15, qPrintable(QString::number(faulty.pulls)));
        QCOMPARE(faulty.losses, faulty.pulls);
        QCOMPARE(faulty.reconnects, faulty.pulls);
        QCOMPARE(faulty.outages, quint64(faulty.losses));
        QCOMPARE(faulty.interruptions, quint64(faulty.losses));
        QCOMPARE(faulty.commands_while_out, std::uint64_t(0));
        QCOMPARE(faulty.wrong, std::uint64_t(0));
        QVERIFY(faulty.end_s > clean.end_s);  // the outages and the re-runs took tank time

        compareWithCleanRun(clean.results, faulty.results);
    }

    void anOutageLongerThanThePatienceFailsTheSweepWithTheTailCentred()
    {
        CablePulls pulls;
        pulls.mean_interval_s = 20.0;
        pulls.min_out_s = pulls.max_out_s = 30.0;  // each longer than 10 failed 1 s reads
        pulls.not_before_s = 60.0;                  // a few tests first
        FaultySweep sweep(0.0, pulls);
        QString error;
        QVERIFY(sweep.open(&error));
        CorruptedStreamRig& rig = sweep.rig;
        SweepRunner& runner = *sweep.runner;
        AcquisitionLoop& loop = sweep.loop;
        runner.setOutagePatienceReads(10);
        QVERIFY(!runner.run(loop, &error));
        QVERIFY2(error.contains("not connected") && error.contains("gave up after 11 failed reads"), qPrintable(error));
        QCOMPARE(runner.state(), SweepRunner::State::Failed);
        QCOMPARE(runner.interruptions(), quint64(1));
        QCOMPARE(rig.commandsWhileOut(), std::uint64_t(0));
        QVERIFY(!runner.results().empty());  // the tests before the pull are kept
    }
};

QTEST_GUILESS_MAIN(TestReliabilityFaults)
#include "tst_reliability_faults.moc"
