// HardwareRig against the simulated FT300 and servo firmware: the Rig contract on real devices.
#include <QtTest>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "devices/hardware_rig.h"
#include "fake_ft300.h"
#include "fake_servo_firmware.h"
#include "support/eventually.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
HardwareRigConfig configFor(const FakeFt300& ft, const FakeServoFirmware* servo)
{
    HardwareRigConfig c;
    c.spec.simulated = false;
    c.spec.ft300_port = ft.portPath();
    if (servo)
        c.spec.servo_port = servo->portPath();
    c.ft300.retry_every_ms = 200;
    c.ft300.lost_after_ms = 400;
    c.servo.boot_wait_ms = 1500;
    return c;
}

QStringList commandsSent(const FakeServoFirmware& fw) { return fw.received().filter(QRegularExpression("^[^?]")); }

// Reads until one read succeeds again (at most `reads` attempts), as a caller riding out an outage.
bool readsAgain(HardwareRig& rig, std::vector<Sample>& samples, int reads, QString* e)
{
    for (int i = 0; i < reads; ++i)
        if (rig.read(samples, 500, e))
            return true;
    return false;
}

// The simulated sensor and servo firmware, and a HardwareRig on them flapping the tail at
// 30 deg / 1 Hz with its first samples read: where the outage tests start.
struct FlappingRig {
    FakeFt300 ft;
    FakeServoFirmware fw;
    std::unique_ptr<HardwareRig> rig;
    std::vector<Sample> samples;

    // `adjust` changes the rig's configuration before it opens.
    bool start(QString* e, const std::function<void(HardwareRigConfig&)>& adjust = {})
    {
        if (!ft.open(e) || !fw.open(e))
            return false;
        HardwareRigConfig c = configFor(ft, &fw);
        if (adjust)
            adjust(c);
        rig = std::make_unique<HardwareRig>(c);
        if (!rig->open(e) || !rig->setWaveform({30, 0, 1}, e))
            return false;
        while (samples.size() < 10)
            if (!rig->read(samples, 2000, e))
                return false;
        return true;
    }
};
}  // namespace

class TestHardwareRig : public QObject {
    Q_OBJECT
private slots:
    void sensorOnlyRigStreamsAndRefusesToFlap()
    {
        FakeFt300 ft;
        QString e;
        QVERIFY2(ft.open(&e), qPrintable(e));
        HardwareRig rig(configFor(ft, nullptr));
        QCOMPARE(rig.kind(), QStringLiteral("hardware"));
        QVERIFY2(rig.open(&e), qPrintable(e));
        QCOMPARE(rig.metadata().value("ft300_firmware").toString(), QStringLiteral("FTS-3.0.2"));
        QCOMPARE(rig.metadata().value("ft300_serial").toString(), QStringLiteral("FTS-1234"));
        QVERIFY(!rig.setWaveform({30, 0, 1}, &e));
        QVERIFY2(e.contains("no servo"), qPrintable(e));
        std::vector<Sample> samples;
        while (samples.size() < 20)
            QVERIFY2(rig.read(samples, 2000, &e), qPrintable(e));
        const std::vector<RawWrench> sent = ft.goodFrames();
        for (std::size_t i = 0; i < samples.size(); ++i) {
            QCOMPARE(samples[i].wrench, decodeWrench(sent[i]));
            QCOMPARE(samples[i].theta_deg, 0.0);
            if (i > 0)
                QVERIFY(samples[i].t_s > samples[i - 1].t_s);
        }
        const StreamHealth h = rig.health();
        QVERIFY(h.connected);
        QVERIFY(h.frames >= 20);
        rig.close();
        QCOMPARE(ft.jams(), 1);
        rig.close();  // twice is harmless
        QCOMPARE(ft.jams(), 1);
    }

    void refusedWaveformNeverReachesTheServo()
    {
        FakeFt300 ft;
        FakeServoFirmware fw;
        QString e;
        QVERIFY(ft.open(&e) && fw.open(&e));
        HardwareRig rig(configFor(ft, &fw));
        QVERIFY2(rig.open(&e), qPrintable(e));
        QVERIFY(!rig.setWaveform({60, 10, 1}, &e));
        QVERIFY2(e.contains("a = 60"), qPrintable(e));
        QVERIFY(commandsSent(fw).filter(QRegularExpression("^W")).isEmpty());
        QVERIFY2(rig.setWaveform({60, 0, 1.4}, &e), qPrintable(e));  // the paper's best regime is allowed
        QCOMPARE(fw.a(), 60.0);
        std::vector<Sample> samples;
        while (samples.size() < 10)
            QVERIFY(rig.read(samples, 2000, &e));
        QCOMPARE(samples.back().waveform.a_deg, 60.0);
        QVERIFY(samples.back().phase_cycles > 0.0);
        rig.close();
        QCOMPARE(commandsSent(fw).back(), QStringLiteral("S"));
        QCOMPARE(fw.a(), 0.0);
    }

    void lostSensorCentresTheTail()
    {
        FlappingRig flapping;
        QString e;
        QVERIFY2(flapping.start(&e), qPrintable(e));
        auto& [ft, fw, rig_ptr, samples] = flapping;
        HardwareRig& rig = *rig_ptr;
        QCOMPARE(fw.a(), 30.0);
        ft.vanish();
        while (rig.read(samples, 5000, &e)) {
        }
        QVERIFY2(e.contains("lost"), qPrintable(e));
        QCOMPARE(fw.a(), 0.0);  // centred at once, not left flapping unobserved
        QCOMPARE(commandsSent(fw).back(), QStringLiteral("S"));
        QVERIFY(!rig.health().connected);
        QVERIFY(rig.health().warning.contains("lost"));
        // While the sensor is out, the tail is not flapped unobserved.
        QVERIFY(!rig.setWaveform({20, 0, 1}, &e));
        QVERIFY2(e.contains("is lost: the tail stays centred"), qPrintable(e));
        QCOMPARE(fw.a(), 0.0);
        QCOMPARE(commandsSent(fw).back(), QStringLiteral("S"));
        rig.close();
    }

    void lostSensorComesBackAndTheRigCarriesOn()
    {
        FlappingRig flapping;
        QString e;
        QVERIFY2(flapping.start(&e), qPrintable(e));
        auto& [ft, fw, rig_ptr, samples] = flapping;
        HardwareRig& rig = *rig_ptr;
        QElapsedTimer wall;
        wall.start();
        ft.vanish();
        while (rig.read(samples, 5000, &e)) {
        }
        QVERIFY2(e.contains("lost"), qPrintable(e));
        QCOMPARE(rig.health().sensor_losses, quint64(1));
        // The read that reported the loss had already stopped the tail.
        QCOMPARE(commandsSent(fw).back(), QStringLiteral("S"));
        QCOMPARE(fw.a(), 0.0);
        const std::size_t before = samples.size();
        const double t_before = samples.back().t_s;
        const double phase_before = samples.back().phase_cycles;
        QTest::qWait(1500);
        const double out_for_s = wall.elapsed() / 1000.0;  // at least: the frames stopped at vanish()
        ft.reappear();
        QVERIFY2(readsAgain(rig, samples, 40, &e), qPrintable(e));
        const double back_after_s = wall.elapsed() / 1000.0;  // at most: the frames are back by now
        const StreamHealth h = rig.health();
        QVERIFY(h.connected);
        QCOMPARE(h.sensor_losses, quint64(1));
        QVERIFY2(h.warning.contains("was lost 1 time(s)"), qPrintable(h.warning));
        QVERIFY(samples.size() > before);
        // Sample time shows the outage: the first sample after it is as far on as the sensor
        // was away, not the next 10 ms slot.
        const double jump_s = samples[before].t_s - t_before;
        QVERIFY2(jump_s > out_for_s - 0.05 && jump_s < back_after_s + 0.05,
                 qPrintable(QString("t_s jumped %1 s over an outage of %2-%3 s").arg(jump_s).arg(out_for_s).arg(back_after_s)));
        for (std::size_t i = before + 1; i < samples.size(); ++i)
            QVERIFY(samples[i].t_s > samples[i - 1].t_s);
        // The health says how long the sensor was away: the slots the sample time skipped.
        QVERIFY2(std::abs(h.sensor_out_s - (jump_s - 0.01)) < 1e-6,
                 qPrintable(QString("out %1 s, t_s jumped %2 s").arg(h.sensor_out_s).arg(jump_s)));
        // The commanded phase ran on only until the tail was centred, when the loss was noticed
        // (200 ms without a frame), not through the whole outage at 1 Hz; centred, it stands.
        const double phase_jump = samples[before].phase_cycles - phase_before;
        QVERIFY2(phase_jump >= 0.15 && phase_jump < 0.5, qPrintable(QString("phase ran %1 cycles").arg(phase_jump)));
        QCOMPARE(samples.back().phase_cycles, samples[before].phase_cycles);
        QCOMPARE(samples[before].waveform.a_deg, 0.0);  // centred, until told to flap again
        QVERIFY2(rig.setWaveform({20, 0, 1}, &e), qPrintable(e));
        QCOMPARE(fw.a(), 20.0);
        rig.close();
        QCOMPARE(fw.a(), 0.0);
    }

    void silentServoLinkStopsTheTailAndTheRigCarriesOnWhenItAnswers()
    {
        FlappingRig flapping;
        QString e;
        QVERIFY2(flapping.start(&e,
                                [](HardwareRigConfig& c) {
                                    c.servo.keepalive_ms = 100;
                                    c.servo.dead_after_ms = 800;
                                }),
                 qPrintable(e));
        auto& [ft, fw, rig_ptr, samples] = flapping;
        HardwareRig& rig = *rig_ptr;
        QCOMPARE(fw.a(), 30.0);
        QCOMPARE(rig.health().servo_losses, quint64(0));
        const int commands_before = commandsSent(fw).size();

        fw.setSilent(true);  // the firmware still hears the host but answers nothing
        int reads = 0;
        while (rig.read(samples, 2000, &e))
            QVERIFY(++reads < 1000);
        QVERIFY2(e.contains("servo link on " + fw.portPath() + " stopped answering") && e.contains("tail commanded to stop"),
                 qPrintable(e));
        // The read that noticed it sent the stop (S, unanswered) before returning.
        QVERIFY(eventually([&] { return commandsSent(fw).size() == commands_before + 1; }, 1000));
        QCOMPARE(commandsSent(fw).back(), QStringLiteral("S"));
        QCOMPARE(fw.a(), 0.0);
        StreamHealth h = rig.health();
        QVERIFY(!h.servo_alive);
        QVERIFY(h.connected);  // the sensor is fine
        QCOMPARE(h.servo_losses, quint64(1));
        QVERIFY2(h.warning.contains("servo link on " + fw.portPath() + " is dead"), qPrintable(h.warning));
        // While it stays silent, reads fail and hand out nothing (the tail's state is unknown).
        const std::size_t before = samples.size();
        const double t_before = samples.back().t_s;
        QVERIFY(!rig.read(samples, 300, &e));
        QVERIFY2(e.contains("silent"), qPrintable(e));
        QCOMPARE(samples.size(), before);

        fw.setSilent(false);
        QVERIFY2(readsAgain(rig, samples, 40, &e), qPrintable(e));
        h = rig.health();
        QVERIFY(h.servo_alive);
        QCOMPARE(h.servo_losses, quint64(1));
        QVERIFY2(h.warning.contains("stopped answering 1 time(s)"), qPrintable(h.warning));
        // The stop was confirmed (a second S, answered) before samples flowed again, all centred.
        QCOMPARE(commandsSent(fw).mid(commands_before), (QStringList{"S", "S"}));
        QVERIFY(samples[before].t_s > t_before);
        for (std::size_t i = before; i < samples.size(); ++i)
            QCOMPARE(samples[i].waveform.a_deg, 0.0);
        QVERIFY2(rig.setWaveform({25, 0, 1}, &e), qPrintable(e));
        QCOMPARE(fw.a(), 25.0);
        rig.close();
        QCOMPARE(fw.a(), 0.0);
    }

    void missingServoPortFailsToOpen()
    {
        FakeFt300 ft;
        QString e;
        QVERIFY(ft.open(&e));
        HardwareRigConfig c = configFor(ft, nullptr);
        c.spec.servo_port = "/dev/finlab-no-servo";
        HardwareRig rig(c);
        QVERIFY(!rig.open(&e));
        QVERIFY2(e.contains("cannot open /dev/finlab-no-servo"), qPrintable(e));
        QCOMPARE(ft.streamStarts(), 0);  // nothing streams when the tail cannot be controlled
    }
};

QTEST_GUILESS_MAIN(TestHardwareRig)
#include "tst_hardware_rig.moc"
