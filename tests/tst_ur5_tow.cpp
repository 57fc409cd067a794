// The UR5 tow client against a loopback server that records the URScript it receives and
// streams state bytes back, as the controller's port 30002 does.
#include <QTcpServer>
#include <QtTest>

#include "devices/ur5_tow.h"
#include "support/ur5_recorder.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
bool eventually(const std::function<bool()>& condition, int timeout_ms = 15000)
{
    QElapsedTimer t;
    t.start();
    while (!condition()) {
        if (t.elapsed() > timeout_ms)
            return false;
        QThread::msleep(5);
    }
    return true;
}
}  // namespace

class TestUr5Tow : public QObject {
    Q_OBJECT
private slots:
    void programsAreUrScript()
    {
        QCOMPARE(Ur5Tow::towProgram({0.05, 0, -0.01}, 0.5, 10),
                 QStringLiteral("def finlab_tow():\n  speedl([0.050000,0.000000,-0.010000,0,0,0], 0.500000, 10.000000)\n"
                                "  stopl(0.500000)\nend\n"));
        QCOMPARE(Ur5Tow::stopProgram(0.5), QStringLiteral("def finlab_stop():\n  stopl(0.500000)\nend\n"));
    }

    void towsAndStopsOverTheSocket()
    {
        RecordingServer server;
        Ur5TowConfig c;
        c.host = "127.0.0.1";
        c.port = server.port();
        Ur5Tow ur5(c);
        QString e;
        QVERIFY2(ur5.connect(&e), qPrintable(e));
        QVERIFY2(ur5.tow({{0.05, 0, 0}, 5}, &e), qPrintable(e));  // 0.25 m of the tank's 0.3048
        const QString tow = Ur5Tow::towProgram({0.05, 0, 0}, 0.5, 5);
        QVERIFY(eventually([&] { return server.received() == tow.toUtf8(); }));
        QVERIFY(eventually([&] { return ur5.bytesDiscarded() >= 1220; }));  // state read and dropped
        QVERIFY(!ur5.tow({{0.3, 0, 0}, 1}, &e));  // above 0.25 m/s
        QVERIFY2(e.contains("0.3 m/s") && e.contains("refused"), qPrintable(e));
        QVERIFY(!ur5.tow({{0.1, 0, 0}, 0}, &e));
        QVERIFY2(e.contains("duration"), qPrintable(e));
        QVERIFY(!ur5.tow({{0.06, 0, 0.08}, 4}, &e));  // 0.1 m/s for 4 s: 0.4 m, into the wall
        QVERIFY2(e.contains("travels 0.400 m, more than the tank's 0.3048 m"), qPrintable(e));
        ur5.close();  // a tow was running: the stop program goes out first
        QVERIFY(eventually([&] { return server.closed(); }));
        QCOMPARE(server.received(), (tow + Ur5Tow::stopProgram(0.5)).toUtf8());
    }

    void unreachableControllerIsAClearError()
    {
        QTcpServer probe;
        probe.listen(QHostAddress::LocalHost, 0);
        const quint16 port = probe.serverPort();
        probe.close();  // nothing listens there now
        Ur5TowConfig c;
        c.host = "127.0.0.1";
        c.port = port;
        Ur5Tow ur5(c);
        QString e;
        QVERIFY(!ur5.connect(&e));
        QVERIFY2(e.contains(QString("127.0.0.1:%1").arg(port)), qPrintable(e));
        QVERIFY(!ur5.tow({{0.1, 0, 0}, 1}, &e));
        QVERIFY2(e.contains("not connected"), qPrintable(e));
    }
};

QTEST_GUILESS_MAIN(TestUr5Tow)
#include "tst_ur5_tow.moc"
