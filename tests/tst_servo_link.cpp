// The servo link's host side against a fake firmware on a pseudo-terminal: what goes on the
// wire, what is refused before it leaves the host, the watchdog kept fed, a dead link noticed.
#include <QtTest>
#include <chrono>
#include <thread>

#include "devices/servo_link.h"
#include "fake_servo_firmware.h"
#include "support/eventually.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
ServoLinkConfig configFor(const FakeServoFirmware& fw)
{
    ServoLinkConfig c;
    c.port = fw.portPath();
    c.boot_wait_ms = 1500;
    return c;
}
}  // namespace

class TestServoLink : public QObject {
    Q_OBJECT
private slots:
    void statusLineParses()
    {
        ServoStatus s;
        QVERIFY(parseServoStatus("STATUS a=30 b=-5 f=1.5 theta=-5 pulse_us=1444 wd_ms=1000 uptime_ms=1234", &s));
        QCOMPARE(s.a_deg, 30.0);
        QCOMPARE(s.b_deg, -5.0);
        QCOMPARE(s.f_hz, 1.5);
        QCOMPARE(s.pulse_us, 1444);
        QCOMPARE(s.watchdog_ms, 1000);
        QCOMPARE(s.uptime_ms, quint64(1234));
        QVERIFY(!parseServoStatus("STATUS a=30 b=x", &s));
        QVERIFY(!parseServoStatus("OK", &s));
    }

    void opensAndSendsWaveforms()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY2(fw.open(&e), qPrintable(e));
        ServoLink link(configFor(fw), RigLimits{});
        QVERIFY2(link.open(&e), qPrintable(e));
        QCOMPARE(link.version(), QString(FakeServoFirmware::kVersion));
        QVERIFY2(link.setWaveform({60, 0, 1.4}, &e), qPrintable(e));
        QCOMPARE(fw.a(), 60.0);
        QCOMPARE(fw.f(), 1.4);
        QVERIFY(link.setWaveform({25.5, -10, 2}, &e));
        QVERIFY(link.hold(12.25, &e));
        QCOMPARE(fw.theta(), 12.25);
        ServoStatus s;
        QVERIFY2(link.requestStatus(&s, &e), qPrintable(e));
        QCOMPARE(s.theta_deg, 12.25);
        QCOMPARE(s.watchdog_ms, 1000);
        link.close();
        const QStringList lines = fw.received();
        const QStringList commands = lines.filter(QRegularExpression("^[^?]"));
        QCOMPARE(commands, (QStringList{"V", "T 1000", "S", "W 60 0 1.4", "W 25.5 -10 2", "P 12.25", "S"}));
        QCOMPARE(fw.theta(), 0.0);  // centred on close
    }

    void refusedCommandsNeverLeaveTheHost()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fw.open(&e));
        ServoLink link(configFor(fw), RigLimits{});
        QVERIFY2(link.open(&e), qPrintable(e));
        const int before = fw.received().filter(QRegularExpression("^[WP]")).size();
        struct Case { TailWaveform w; const char* says; };
        for (const Case& c : {Case{{30, 25, 1}, "b = 25"}, Case{{50, 15, 1}, "a = 50"}, Case{{60, 0, 1.5}, "a * f = 90"}}) {
            QVERIFY(!link.setWaveform(c.w, &e));
            QVERIFY2(e.contains(c.says) && e.contains("refused before sending"), qPrintable(e));
        }
        QVERIFY(!link.hold(75, &e));
        QVERIFY2(e.contains("theta = 75"), qPrintable(e));
        QCOMPARE(fw.received().filter(QRegularExpression("^[WP]")).size(), before);
        QCOMPARE(fw.a(), 0.0);
    }

    void firmwareRefusalIsReported()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fw.open(&e));
        ServoLinkConfig c = configFor(fw);
        c.watchdog_ms = 50;  // below the firmware's 100 ms minimum
        ServoLink link(c, RigLimits{});
        QVERIFY(!link.open(&e));
        QVERIFY2(e.contains("T 50") && e.contains("ERR out of range"), qPrintable(e));
    }

    void keepAliveFeedsTheWatchdog()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fw.open(&e));
        ServoLinkConfig c = configFor(fw);
        c.watchdog_ms = 300;
        c.keepalive_ms = 60;
        ServoLink link(c, RigLimits{});
        QVERIFY2(link.open(&e), qPrintable(e));
        QVERIFY(link.setWaveform({30, 0, 1}, &e));
        // Several watchdog periods with no command from the caller: the keep-alive holds it off.
        QVERIFY(eventually([&] { return fw.received().count("?") >= 20; }));
        QCOMPARE(fw.watchdogTrips(), 0);
        QCOMPARE(fw.a(), 30.0);
        QVERIFY(link.alive());
        QVERIFY(link.lastStatus().valid);
        QCOMPARE(link.lastStatus().a_deg, 30.0);
    }

    void deadLinkIsNoticed()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fw.open(&e));
        ServoLinkConfig c = configFor(fw);
        c.dead_after_ms = 300;
        ServoLink link(c, RigLimits{});
        QVERIFY2(link.open(&e), qPrintable(e));
        QVERIFY(link.alive());
        fw.setSilent(true);
        QVERIFY(eventually([&] { return !link.alive(); }));
        QVERIFY(!link.setWaveform({30, 0, 1}, &e));
        QVERIFY2(e.contains("no answer"), qPrintable(e));
    }

    void noFirmwareIsAClearError()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fw.open(&e));
        fw.setSilent(true);
        ServoLinkConfig c = configFor(fw);
        c.boot_wait_ms = 600;
        ServoLink link(c, RigLimits{});
        QVERIFY(!link.open(&e));
        QVERIFY2(e.contains("no firmware answers on " + fw.portPath()), qPrintable(e));
    }

    void unsolicitedWatchdogIsCounted()
    {
        FakeServoFirmware fw;
        QString e;
        QVERIFY(fw.open(&e));
        ServoLinkConfig c = configFor(fw);
        c.watchdog_ms = 200;
        c.keepalive_ms = 5000;  // the host "forgets" to feed it
        c.dead_after_ms = 10000;
        ServoLink link(c, RigLimits{});
        QVERIFY2(link.open(&e), qPrintable(e));
        QVERIFY(link.setWaveform({30, 0, 1}, &e));
        QVERIFY(eventually([&] { return link.watchdogTrips() == 1; }));
        QCOMPARE(fw.a(), 0.0);
    }
};

QTEST_GUILESS_MAIN(TestServoLink)
#include "tst_servo_link.moc"
