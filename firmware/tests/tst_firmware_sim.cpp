// The real servo firmware ELF running in simavr (atmega328p, 16 MHz, simulated time): what it
// answers on its UART and the pulse widths it commands on D9.
#include <QRegularExpression>
#include <QtTest>
#include <cmath>
#include <memory>

#include "servo_sim.h"

using finlab::firmware::ServoSim;

namespace {
constexpr double kFrame = 0.020;

double mappedPulse(double theta_deg) { return 1500.0 + theta_deg * 1000.0 / 90.0; }

std::unique_ptr<ServoSim> boot()
{
    auto sim = std::make_unique<ServoSim>(FINLAB_SERVO_ELF);
    sim->run(0.1);
    return sim;
}

QString reply(ServoSim& sim, const std::string& line)
{
    const auto r = sim.request(line);
    return r ? QString::fromStdString(r->text) : QString("(no reply)");
}

// Waits until `offset` seconds into the current frame, so a command sent now is taken well
// inside a frame rather than on a boundary.
void alignToFrame(ServoSim& sim, double offset)
{
    const auto f = sim.frames();
    QVERIFY(!f.empty());
    double start = f.back().t;
    while (start + offset < sim.now())
        start += kFrame;
    sim.runUntil(start + offset);
}

// Frames that began in [from, to).
std::vector<ServoSim::Frame> framesBetween(const ServoSim& sim, double from, double to)
{
    std::vector<ServoSim::Frame> out;
    for (const auto& f : sim.frames())
        if (f.t >= from && f.t < to)
            out.push_back(f);
    return out;
}

double statusField(const QString& status, const QString& name)
{
    const auto m = QRegularExpression(" " + name + "=(-?[0-9.]+)").match(status);
    return m.hasMatch() ? m.captured(1).toDouble() : NAN;
}
}  // namespace

class TestFirmwareSim : public QObject {
    Q_OBJECT
private slots:
    void bootsCentredAt50Hz()
    {
        auto sim = boot();
        sim->run(0.3);
        const auto pins = sim->pinPulses();
        QVERIFY2(pins.size() >= 19, qPrintable(QString::number(pins.size())));
        for (const auto& p : pins)
            QVERIFY2(std::abs(p.pulse_us - 1500.0) <= 1.0, qPrintable(QString::number(p.pulse_us)));
        const auto frames = sim->frames();
        for (std::size_t i = 1; i < frames.size(); ++i) {
            QVERIFY2(std::abs(frames[i].pulse_us - 1500.0) <= 1.0, qPrintable(QString::number(frames[i].pulse_us)));
            QVERIFY(std::abs(frames[i].t - frames[i - 1].t - kFrame) < 1e-6);
        }
        QCOMPARE(statusField(reply(*sim, "?"), "pulse_us"), 1500.0);
    }

    void followsTheWaveformWithin5us()
    {
        auto sim = boot();
        QCOMPARE(reply(*sim, "T 5000"), QString("OK"));  // the host stays quiet while it measures
        alignToFrame(*sim, 0.005);
        QCOMPARE(reply(*sim, "W 30 0 1"), QString("OK"));
        // The waveform's t = 0 is the first frame that begins after the command was taken.
        const double taken = sim->lastByteSentAt();
        sim->run(2.6);
        const auto frames = sim->frames();
        double t0 = NAN;
        for (const auto& f : frames)
            if (f.t > taken) {
                t0 = f.t;
                break;
            }
        QVERIFY(!std::isnan(t0));
        double worst = 0, lo = 1e9, hi = 0;
        int n = 0;
        for (const auto& f : frames) {
            if (f.t < taken) {
                QVERIFY(std::abs(f.pulse_us - 1500.0) <= 1.0);  // centred until then
                continue;
            }
            if (f.t > t0 + 2.5)
                break;
            const double expected = mappedPulse(30.0 * std::sin(2.0 * M_PI * 1.0 * (f.t - t0)));
            worst = std::max(worst, std::abs(f.pulse_us - expected));
            lo = std::min(lo, f.pulse_us);
            hi = std::max(hi, f.pulse_us);
            ++n;
        }
        qInfo("W 30 0 1: %d frames over 2.5 s, worst |pulse - mapping| = %.2f us, range %.1f..%.1f us", n, worst, lo, hi);
        QVERIFY(n >= 120);
        QVERIFY2(worst <= 5.0, qPrintable(QString::number(worst)));
        QVERIFY(hi > mappedPulse(29.5) && lo < mappedPulse(-29.5));  // the full stroke, both ways
    }

    void changesWaveformWithoutAPhaseJump()
    {
        auto sim = boot();
        alignToFrame(*sim, 0.005);
        QCOMPARE(reply(*sim, "W 30 0 1"), QString("OK"));
        const double first = sim->lastByteSentAt();
        sim->run(0.31);
        alignToFrame(*sim, 0.007);
        QCOMPARE(reply(*sim, "W 20 10 2"), QString("OK"));
        const double second = sim->lastByteSentAt();
        sim->run(1.0);
        // The model: each frame's phase is the previous one's plus f * 20 ms of the waveform
        // that computed it; a new (a, b, f) applies from the first frame after it was taken.
        double phase = 0, worst = 0;
        bool started = false, prev_new = false;
        int n = 0;
        for (const auto& f : sim->frames()) {
            if (f.t < first)
                continue;
            const bool is_new = f.t > second;
            if (started)
                phase += (prev_new ? 2.0 : 1.0) * kFrame;
            started = true;
            prev_new = is_new;
            const double theta = is_new ? 10.0 + 20.0 * std::sin(2 * M_PI * phase) : 30.0 * std::sin(2 * M_PI * phase);
            worst = std::max(worst, std::abs(f.pulse_us - mappedPulse(theta)));
            ++n;
        }
        qInfo("W 30 0 1 then W 20 10 2: %d frames, worst |pulse - phase-continuous model| = %.2f us", n, worst);
        QVERIFY(n > 60);
        QVERIFY2(worst <= 5.0, qPrintable(QString::number(worst)));
    }

    void holdsStopsAndReports()
    {
        auto sim = boot();
        const QRegularExpression version("^VERSION finlab-servo [0-9]+\\.[0-9]+\\.[0-9]+ atmega328p$");
        QVERIFY2(version.match(reply(*sim, "V")).hasMatch(), qPrintable(reply(*sim, "V")));

        QCOMPARE(reply(*sim, "P 45"), QString("OK"));
        sim->run(0.05);
        const double held = sim->frames().back().pulse_us;
        QVERIFY2(std::abs(held - mappedPulse(45)) <= 1.0, qPrintable(QString::number(held)));
        const QString status = reply(*sim, "?");
        const QRegularExpression shape(
            "^STATUS a=-?[0-9]+\\.[0-9]{2} b=-?[0-9]+\\.[0-9]{2} f=[0-9]+\\.[0-9]{3} theta=-?[0-9]+\\.[0-9]{2} "
            "pulse_us=[0-9]+ wd_ms=[0-9]+ uptime_ms=[0-9]+$");
        QVERIFY2(shape.match(status).hasMatch(), qPrintable(status));
        QCOMPARE(statusField(status, "theta"), 45.0);
        QCOMPARE(statusField(status, "pulse_us"), 2000.0);
        QCOMPARE(statusField(status, "wd_ms"), 1000.0);
        // Uptime counts from power-on, read when the request's last byte was taken.
        QVERIFY2(std::abs(statusField(status, "uptime_ms") - sim->lastByteSentAt() * 1000) < 1.5, qPrintable(status));

        QCOMPARE(reply(*sim, "W 30 -10 1.5"), QString("OK"));
        const QString flapping = reply(*sim, "?\r");  // "\r\n" line ends work as well
        QCOMPARE(statusField(flapping, "a"), 30.0);
        QCOMPARE(statusField(flapping, "b"), -10.0);
        QCOMPARE(statusField(flapping, "f"), 1.5);

        QCOMPARE(reply(*sim, "S"), QString("OK"));
        const double stopped_at = sim->now();
        sim->run(0.1);
        for (const auto& f : framesBetween(*sim, stopped_at + kFrame, sim->now()))
            QVERIFY2(std::abs(f.pulse_us - 1500.0) <= 1.0, qPrintable(QString::number(f.pulse_us)));
        const QString centred = reply(*sim, "?");
        QVERIFY2(centred.startsWith("STATUS a=0.00 b=0.00 f=0.000 theta=0.00 pulse_us=1500 wd_ms=1000 "), qPrintable(centred));

        QCOMPARE(reply(*sim, "T 250"), QString("OK"));
        QCOMPARE(statusField(reply(*sim, "?"), "wd_ms"), 250.0);
        QCOMPARE(reply(*sim, "T 50"), QString("ERR out of range"));
        QCOMPARE(statusField(reply(*sim, "?"), "wd_ms"), 250.0);
    }

    void refusesBadLinesAndKeepsTheCommand()
    {
        auto sim = boot();
        QCOMPARE(reply(*sim, "W 30 0 1"), QString("OK"));
        QCOMPARE(reply(*sim, "X 1"), QString("ERR unknown command"));
        QCOMPARE(reply(*sim, "w 30 0 1"), QString("ERR unknown command"));
        QCOMPARE(reply(*sim, "W 30 0 abc"), QString("ERR bad number"));
        QCOMPARE(reply(*sim, "W 30 0"), QString("ERR bad number"));
        QCOMPARE(reply(*sim, "P 1e1"), QString("ERR bad number"));
        QCOMPARE(reply(*sim, "W 90 0 0.5"), QString("ERR out of range"));
        QCOMPARE(reply(*sim, "W 60 0 1.5"), QString("ERR out of range"));
        QCOMPARE(reply(*sim, "W 10 25 1"), QString("ERR out of range"));
        QCOMPARE(reply(*sim, "P 61"), QString("ERR out of range"));
        QCOMPARE(reply(*sim, "T 20000"), QString("ERR out of range"));
        QCOMPARE(reply(*sim, std::string(100, 'W')), QString("ERR line too long"));
        QCOMPARE(reply(*sim, "W 60 0 1.4"), QString("OK"));  // the paper's best point is inside
        QCOMPARE(reply(*sim, "W 30 0 1"), QString("OK"));
        // Nothing refused reached the servo: still the last accepted wave, within the stroke.
        const QString status = reply(*sim, "?");
        QCOMPARE(statusField(status, "a"), 30.0);
        QCOMPARE(statusField(status, "f"), 1.0);
        sim->run(1.0);
        for (const auto& f : framesBetween(*sim, sim->now() - 0.9, sim->now()))
            QVERIFY2(f.pulse_us > mappedPulse(-30.5) && f.pulse_us < mappedPulse(30.5), qPrintable(QString::number(f.pulse_us)));
        QVERIFY(sim->pendingLines().empty());  // and nothing unasked was said
    }

    void centresWhenTheHostFallsSilent()
    {
        auto sim = boot();
        QCOMPARE(reply(*sim, "W 30 0 1"), QString("OK"));
        // Fed every 0.5 s it keeps flapping.
        for (int i = 0; i < 6; ++i) {
            sim->run(0.5);
            QVERIFY(statusField(reply(*sim, "?"), "a") == 30.0);
        }
        QVERIFY(sim->pendingLines().empty());
        const double silent_from = sim->lastByteSentAt();
        sim->runUntil(silent_from + 0.25);  // away from the centre, so the stop shows
        QVERIFY(std::abs(sim->frames().back().pulse_us - 1500.0) > 50.0);
        const auto line = sim->readLine(1.5);
        QVERIFY(line);
        QCOMPARE(QString::fromStdString(line->text), QString("WATCHDOG"));
        const double after = line->t - silent_from;
        QVERIFY2(after >= 1.0 && after <= 1.2, qPrintable(QString::number(after)));
        sim->runUntil(silent_from + 1.5);
        const auto centred = framesBetween(*sim, silent_from + 1.2, sim->now());
        QVERIFY(centred.size() >= 10);
        for (const auto& f : centred)
            QVERIFY2(std::abs(f.pulse_us - 1500.0) <= 1.0, qPrintable(QString::number(f.pulse_us)));
        double first_centred = NAN;
        for (const auto& f : framesBetween(*sim, silent_from, sim->now()))
            if (std::abs(f.pulse_us - 1500.0) <= 1.0 && std::isnan(first_centred))
                first_centred = f.t - silent_from;
            else if (std::abs(f.pulse_us - 1500.0) > 1.0)
                first_centred = NAN;
        qInfo("silent from %.4f s: WATCHDOG after %.4f s, centred pulses from %.4f s", silent_from, after, first_centred);
        QVERIFY(first_centred <= 1.2);
        QVERIFY(sim->pendingLines().empty());  // one WATCHDOG per silence

        // A shorter timeout takes effect.
        QCOMPARE(reply(*sim, "T 250"), QString("OK"));
        QCOMPARE(reply(*sim, "W 20 0 1"), QString("OK"));
        const double quiet = sim->lastByteSentAt();
        const auto early = sim->readLine(1.0);
        QVERIFY(early && early->text == "WATCHDOG");
        QVERIFY2(early->t - quiet >= 0.25 && early->t - quiet <= 0.3, qPrintable(QString::number(early->t - quiet)));
    }

    void avrWatchdogRebootsAHungFirmwareCentred()
    {
        auto sim = boot();
        QCOMPARE(reply(*sim, "T 10000"), QString("OK"));
        QCOMPARE(reply(*sim, "W 30 0 1"), QString("OK"));
        sim->run(0.2);
        while (!sim->hangMainLoop())  // the main loop sleeps between interrupts
            sim->run(0.0005);
        const double hung_at = sim->now();
        // Hung: interrupts still flap the tail, but no line is answered.
        QVERIFY(!sim->request("?", 0.1));
        QVERIFY(std::abs(sim->frames().back().pulse_us - 1500.0) > 50.0);
        sim->runUntil(hung_at + 0.5);
        QCOMPARE(int(sim->resets().size()), 1);
        const double reset_after = sim->resets().front() - hung_at;
        qInfo("hung at %.4f s, AVR watchdog reset %.4f s later", hung_at, reset_after);
        QVERIFY2(reset_after > 0.2 && reset_after < 0.3, qPrintable(QString::number(reset_after)));
        const auto after = framesBetween(*sim, sim->resets().front(), sim->now());
        QVERIFY(after.size() >= 10);
        for (const auto& f : after)
            QVERIFY2(std::abs(f.pulse_us - 1500.0) <= 1.0, qPrintable(QString::number(f.pulse_us)));
        // A fresh boot: answering again, centred, its uptime counted from the reset.
        const QString status = reply(*sim, "?");
        QVERIFY2(status.startsWith("STATUS a=0.00 b=0.00 f=0.000 theta=0.00 pulse_us=1500 wd_ms=1000 "), qPrintable(status));
        QVERIFY(statusField(status, "uptime_ms") < (sim->now() - sim->resets().front()) * 1000 + 1);
    }
};

QTEST_APPLESS_MAIN(TestFirmwareSim)
#include "tst_firmware_sim.moc"
