// The host's servo link against the real firmware: finlab-servo-sim runs the ELF in simavr in
// real time on a pseudo-terminal, and ServoLink talks to it as it would to an Uno.
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>
#include <cmath>

#include "devices/servo_link.h"

using namespace finlab;

class TestServoLinkFirmware : public QObject {
    Q_OBJECT
private slots:
    void linkDrivesTheRealFirmware()
    {
        QProcess sim;
        sim.start(FINLAB_SERVO_SIM, {});
        QVERIFY(sim.waitForStarted());
        QVERIFY(sim.waitForReadyRead(10000));
        const QString banner = QString::fromUtf8(sim.readLine()).trimmed();
        const auto m = QRegularExpression(" on (/dev/\\S+)$").match(banner);
        QVERIFY2(m.hasMatch(), qPrintable(banner));

        ServoLinkConfig config;
        config.port = m.captured(1);
        config.boot_wait_ms = 200;  // no bootloader to wait for
        ServoLink link(config, RigLimits{});
        QString error;
        QVERIFY2(link.open(&error), qPrintable(error));
        QVERIFY2(link.version().startsWith("VERSION finlab-servo"), qPrintable(link.version()));

        QVERIFY2(link.setWaveform({30, 0, 1}, &error), qPrintable(error));
        ServoStatus st;
        QVERIFY2(link.requestStatus(&st, &error), qPrintable(error));
        QVERIFY(st.valid);
        QCOMPARE(st.a_deg, 30.0);
        QCOMPARE(st.f_hz, 1.0);
        QVERIFY(std::abs(st.pulse_us - (1500 + st.theta_deg * 1000.0 / 90.0)) <= 1.0);

        // Outside the limits: refused on the host, nothing sent, the firmware keeps flapping.
        QVERIFY(!link.setWaveform({90, 0, 1}, &error));
        QVERIFY2(error.contains("a = 90"), qPrintable(error));
        QVERIFY(link.requestStatus(&st, &error));
        QCOMPARE(st.a_deg, 30.0);

        // Idle for longer than the firmware's 1 s watchdog: the keep-alive holds the link.
        QTest::qWait(2000);
        QCOMPARE(link.watchdogTrips(), 0);
        QVERIFY(link.alive());
        QVERIFY(link.requestStatus(&st, &error));
        QCOMPARE(st.a_deg, 30.0);

        QVERIFY2(link.hold(9.0, &error), qPrintable(error));
        QTest::qWait(100);  // the next 20 ms frame
        QVERIFY(link.requestStatus(&st, &error));
        QVERIFY(std::abs(st.theta_deg - 9.0) < 1e-6);
        QCOMPARE(st.pulse_us, 1600);

        QVERIFY(link.centre(&error));
        QTest::qWait(100);
        QVERIFY(link.requestStatus(&st, &error));
        QCOMPARE(st.pulse_us, 1500);
        link.close();
        sim.terminate();
        QVERIFY(sim.waitForFinished(5000));
    }
};

QTEST_GUILESS_MAIN(TestServoLinkFirmware)
#include "tst_servo_link_firmware.moc"
