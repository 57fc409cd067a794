// HardwareRig against the simulated FT300 and servo firmware: the Rig contract on real devices.
#include <QtTest>

#include "devices/hardware_rig.h"
#include "fake_ft300.h"
#include "fake_servo_firmware.h"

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
        FakeFt300 ft;
        FakeServoFirmware fw;
        QString e;
        QVERIFY(ft.open(&e) && fw.open(&e));
        HardwareRig rig(configFor(ft, &fw));
        QVERIFY2(rig.open(&e), qPrintable(e));
        QVERIFY(rig.setWaveform({30, 0, 1}, &e));
        std::vector<Sample> samples;
        while (samples.size() < 10)
            QVERIFY(rig.read(samples, 2000, &e));
        QCOMPARE(fw.a(), 30.0);
        ft.vanish();
        while (rig.read(samples, 5000, &e)) {
        }
        QVERIFY2(e.contains("lost"), qPrintable(e));
        QCOMPARE(fw.a(), 0.0);  // centred at once, not left flapping unobserved
        QCOMPARE(commandsSent(fw).back(), QStringLiteral("S"));
        QVERIFY(!rig.health().connected);
        QVERIFY(rig.health().warning.contains("lost"));
        rig.close();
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
