// finlab-servo-sim as a serial client meets it: a pseudo-terminal opened with QSerialPort at
// 115200 8N1, the real firmware answering in real time.
#include <QProcess>
#include <QRegularExpression>
#include <QSerialPort>
#include <QtTest>

namespace {
// The next line from the port, or an empty string after `wait_ms` of silence.
QString readLine(QSerialPort& port, QByteArray& pending, int wait_ms = 5000)
{
    QDeadlineTimer deadline(wait_ms);
    while (!pending.contains('\n') && !deadline.hasExpired()) {
        // Read what is buffered even when no new readyRead came: an earlier wait may have
        // buffered it already.
        if (port.bytesAvailable() == 0)
            port.waitForReadyRead(static_cast<int>(std::max<qint64>(1, deadline.remainingTime())));
        pending += port.readAll();
    }
    const int nl = pending.indexOf('\n');
    if (nl < 0)
        return {};
    const QString line = QString::fromLatin1(pending.left(nl));
    pending.remove(0, nl + 1);
    return line;
}
}  // namespace

class TestServoSimPty : public QObject {
    Q_OBJECT
private slots:
    void answersASerialClient()
    {
        QProcess sim;
        sim.start(FINLAB_SERVO_SIM, {});
        QVERIFY(sim.waitForStarted());
        QVERIFY(sim.waitForReadyRead(10000));
        const QString banner = QString::fromUtf8(sim.readLine()).trimmed();
        const auto m = QRegularExpression(" on (/dev/\\S+)$").match(banner);
        QVERIFY2(m.hasMatch(), qPrintable(banner));

        QSerialPort port(m.captured(1));
        port.setBaudRate(115200);
        port.setDataBits(QSerialPort::Data8);
        port.setParity(QSerialPort::NoParity);
        port.setStopBits(QSerialPort::OneStop);
        QVERIFY2(port.open(QIODevice::ReadWrite), qPrintable(port.errorString()));
        QByteArray pending;

        port.write("V\r\n");
        QVERIFY(QRegularExpression("^VERSION finlab-servo \\S+ atmega328p$").match(readLine(port, pending)).hasMatch());
        port.write("W 30 0 1\n");
        QCOMPARE(readLine(port, pending), QString("OK"));
        port.write("W 90 0 1\n");
        QCOMPARE(readLine(port, pending), QString("ERR out of range"));
        port.write("?\n");
        const QString status = readLine(port, pending);
        QVERIFY2(status.startsWith("STATUS a=30.00 b=0.00 f=1.000 theta="), qPrintable(status));
        // Left alone, the firmware centres the tail and says so.
        port.write("T 200\n");
        QCOMPARE(readLine(port, pending), QString("OK"));
        QCOMPARE(readLine(port, pending, 10000), QString("WATCHDOG"));
        QTest::qWait(100);  // the centred pulse starts with the next 20 ms frame
        port.write("?\n");
        const QString centred = readLine(port, pending);
        QVERIFY2(centred.contains(" pulse_us=1500 "), qPrintable(centred));

        port.close();
        sim.terminate();
        QVERIFY(sim.waitForFinished(5000));
        QCOMPARE(sim.exitCode(), 0);
    }
};

QTEST_GUILESS_MAIN(TestServoSimPty)
#include "tst_servo_sim_pty.moc"
