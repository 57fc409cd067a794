// The firmware's line protocol and waveform code, compiled for the host: what the servo accepts,
// what it refuses and why, and the angles and pulses it commands.
#include <QtTest>
#include <cmath>
#include <random>
#include <string>

#include "line_protocol.h"
#include "servo_wave.h"

namespace {
lp_result parse(const std::string& line, lp_command* cmd = nullptr)
{
    lp_command dummy;
    return lp_parse_line(line.data(), line.size(), cmd ? cmd : &dummy);
}

// Feeds bytes to a reader and collects the events and lines it produces.
struct Fed {
    QStringList lines;
    int too_long = 0;
};
Fed feed(lp_reader& r, const std::string& bytes)
{
    Fed out;
    for (char c : bytes) {
        const lp_reader_event e = lp_reader_feed(&r, c);
        if (e == LP_READER_LINE)
            out.lines << QString::fromLatin1(r.buf, r.len);
        else if (e == LP_READER_TOO_LONG)
            ++out.too_long;
    }
    return out;
}
}  // namespace

class TestLineProtocol : public QObject {
    Q_OBJECT
private slots:
    void parsesEachCommand()
    {
        lp_command c;
        QCOMPARE(parse("W 30 0 1", &c), LP_OK);
        QCOMPARE(c.kind, LP_CMD_WAVE);
        QCOMPARE(c.a_deg, 30.0f);
        QCOMPARE(c.b_deg, 0.0f);
        QCOMPARE(c.f_hz, 1.0f);
        QCOMPARE(parse("  W\t12.5  -7.25 +1.75 \r", &c), LP_OK);
        QCOMPARE(c.a_deg, 12.5f);
        QCOMPARE(c.b_deg, -7.25f);
        QCOMPARE(c.f_hz, 1.75f);
        QCOMPARE(parse("P -42.5", &c), LP_OK);
        QCOMPARE(c.kind, LP_CMD_HOLD);
        QCOMPARE(c.theta_deg, -42.5f);
        QCOMPARE(parse("S", &c), LP_OK);
        QCOMPARE(c.kind, LP_CMD_STOP);
        QCOMPARE(parse("T 250", &c), LP_OK);
        QCOMPARE(c.kind, LP_CMD_TIMEOUT);
        QCOMPARE(c.timeout_ms, uint16_t(250));
        QCOMPARE(parse("?", &c), LP_OK);
        QCOMPARE(c.kind, LP_CMD_STATUS);
        QCOMPARE(parse("V", &c), LP_OK);
        QCOMPARE(c.kind, LP_CMD_VERSION);
        QCOMPARE(parse(".5e", &c), LP_ERR_UNKNOWN_COMMAND);
    }

    void offsetOnlyWaveNeedsNoFrequency()
    {
        lp_command c;
        QCOMPARE(parse("W 0 15 0", &c), LP_OK);
        QCOMPARE(c.b_deg, 15.0f);
        QCOMPARE(parse("W 0 15 3", &c), LP_OK);
        QCOMPARE(c.f_hz, 0.0f);  // no amplitude, nothing to oscillate
    }

    void rangeLimitsAtTheirEdges_data()
    {
        QTest::addColumn<QString>("line");
        QTest::addColumn<int>("result");
        QTest::newRow("paper best a*f = 84") << "W 60 0 1.4" << int(LP_OK);
        QTest::newRow("a*f just over 84") << "W 60 0 1.41" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("a + |b| = 60") << "W 40 -20 2" << int(LP_OK);
        QTest::newRow("a + |b| over 60") << "W 40.1 20 1" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("|b| over 20") << "W 0 20.1 0" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("a = 90") << "W 90 0 0.5" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("negative a") << "W -10 0 1" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("a without f") << "W 10 0 0" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("negative f") << "W 10 0 -1" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("f over 20 Hz") << "W 1 0 21" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("hold 60") << "P 60" << int(LP_OK);
        QTest::newRow("hold -60") << "P -60" << int(LP_OK);
        QTest::newRow("hold 60.5") << "P 60.5" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("timeout 100") << "T 100" << int(LP_OK);
        QTest::newRow("timeout 10000") << "T 10000" << int(LP_OK);
        QTest::newRow("timeout 99") << "T 99" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("timeout 10001") << "T 10001" << int(LP_ERR_OUT_OF_RANGE);
        QTest::newRow("huge number") << "P 123456789012345678901234567890" << int(LP_ERR_OUT_OF_RANGE);
    }
    void rangeLimitsAtTheirEdges()
    {
        QFETCH(QString, line);
        QFETCH(int, result);
        QCOMPARE(int(parse(line.toStdString())), result);
    }

    void refusesWhatIsNotANumber_data()
    {
        QTest::addColumn<QString>("line");
        for (const char* l : {"W 30 0", "W 30 0 1 2", "W 3e1 0 1", "W 1.2.3 0 1", "W - 0 1", "W . 0 1",
                              "W 0x10 0 1", "P nan", "P inf", "P", "P 1,5", "T 100.5", "T abc", "S 1",
                              "? x", "V 2", "W 30 0 1x"})
            QTest::newRow(l) << l;
    }
    void refusesWhatIsNotANumber()
    {
        QFETCH(QString, line);
        QCOMPARE(parse(line.toStdString()), LP_ERR_BAD_NUMBER);
    }

    void refusesUnknownCommands()
    {
        for (const char* l : {"X", "w 30 0 1", "STOP", "Wx 1 2 3", "!", "0"})
            QCOMPARE(parse(l), LP_ERR_UNKNOWN_COMMAND);
        QCOMPARE(parse(""), LP_EMPTY);
        QCOMPARE(parse(" \t\r"), LP_EMPTY);
    }

    void errorRepliesNameTheReason()
    {
        QCOMPARE(QString(lp_error_reply(LP_ERR_UNKNOWN_COMMAND)), QString("ERR unknown command"));
        QCOMPARE(QString(lp_error_reply(LP_ERR_BAD_NUMBER)), QString("ERR bad number"));
        QCOMPARE(QString(lp_error_reply(LP_ERR_OUT_OF_RANGE)), QString("ERR out of range"));
        QCOMPARE(QString(lp_error_reply(LP_ERR_LINE_TOO_LONG)), QString("ERR line too long"));
        QVERIFY(lp_error_reply(LP_OK) == nullptr);
    }

    void readerSplitsLinesAndDropsCarriageReturns()
    {
        lp_reader r;
        lp_reader_init(&r);
        const Fed f = feed(r, "W 30 0 1\r\n?\n\nP 5");
        QCOMPARE(f.lines, QStringList({"W 30 0 1", "?", ""}));
        QCOMPARE(f.too_long, 0);
        QCOMPARE(feed(r, "\n").lines, QStringList({"P 5"}));
    }

    void readerRefusesLongLinesOnceAndRecovers()
    {
        lp_reader r;
        lp_reader_init(&r);
        const std::string longest(LP_MAX_LINE, 'x');
        QCOMPARE(feed(r, longest + "\n").lines.size(), 1);
        const Fed f = feed(r, longest + "yy W 1 0 1\r\nS\n");
        QCOMPARE(f.too_long, 1);
        QCOMPARE(f.lines, QStringList({"S"}));
        QCOMPARE(parse(longest + "y"), LP_ERR_LINE_TOO_LONG);
    }

    void everyAcceptedLineIsInsideTheLimits()
    {
        // Random lines from the protocol's own alphabet: whatever is accepted obeys the limits.
        std::mt19937 rng(3);
        const std::string alphabet = "WPST?V 0123456789.-+\t\rx";
        lp_reader r;
        lp_reader_init(&r);
        int lines = 0, accepted = 0;
        for (int i = 0; i < 400000; ++i) {
            const char c = (rng() % 12 == 0) ? '\n' : alphabet[rng() % alphabet.size()];
            if (lp_reader_feed(&r, c) != LP_READER_LINE)
                continue;
            ++lines;
            lp_command cmd;
            if (lp_parse_line(r.buf, r.len, &cmd) != LP_OK)
                continue;
            ++accepted;
            if (cmd.kind == LP_CMD_WAVE) {
                QVERIFY(std::abs(cmd.b_deg) <= 20.001f);
                QVERIFY(cmd.a_deg >= 0 && cmd.a_deg <= 60.001f - std::abs(cmd.b_deg));
                QVERIFY(cmd.a_deg * cmd.f_hz <= 84.001f);
                QVERIFY(cmd.a_deg == 0 || cmd.f_hz > 0);
            } else if (cmd.kind == LP_CMD_HOLD) {
                QVERIFY(std::abs(cmd.theta_deg) <= 60.001f);
            } else if (cmd.kind == LP_CMD_TIMEOUT) {
                QVERIFY(cmd.timeout_ms >= 100 && cmd.timeout_ms <= 10000);
            }
        }
        QVERIFY(lines > 20000);
        qInfo("%d random lines, %d accepted", lines, accepted);
        QVERIFY(accepted > 100);  // the generator does reach valid commands
    }

    void formatsTheStatusLine()
    {
        const lp_status s{30.0f, -5.5f, 1.4f, -12.345f, 1363, 1000, 123456789u};
        char buf[128];
        const size_t n = lp_format_status(buf, sizeof buf, &s);
        const QString expected = "STATUS a=30.00 b=-5.50 f=1.400 theta=-12.35 pulse_us=1363 wd_ms=1000 uptime_ms=123456789";
        QCOMPARE(QString(buf), expected);
        QCOMPARE(int(n), expected.size());
        const lp_status zero{0.0f, -0.001f, 0.0f, 0.0f, 1500, 100, 0};
        lp_format_status(buf, sizeof buf, &zero);
        QCOMPARE(QString(buf), QString("STATUS a=0.00 b=0.00 f=0.000 theta=0.00 pulse_us=1500 wd_ms=100 uptime_ms=0"));
        QCOMPARE(int(lp_format_status(buf, 40, &s)), 0);  // does not fit: nothing half-written is sent
    }

    void mapsAnglesToPulses()
    {
        QCOMPARE(sw_pulse_us(0.0f), uint16_t(1500));
        QCOMPARE(sw_pulse_us(90.0f), uint16_t(2500));
        QCOMPARE(sw_pulse_us(-90.0f), uint16_t(500));
        QCOMPARE(sw_pulse_us(30.0f), uint16_t(1833));
        QCOMPARE(sw_pulse_us(-30.0f), uint16_t(1167));
        QCOMPARE(sw_pulse_us(135.0f), uint16_t(2500));
        QCOMPARE(sw_pulse_us(-200.0f), uint16_t(500));
        QCOMPARE(sw_pulse_us(NAN), uint16_t(500));
    }

    void waveformIsPhaseContinuous()
    {
        sw_wave w;
        sw_stop(&w);
        QCOMPARE(sw_theta(&w), 0.0f);
        sw_set_wave(&w, 30.0f, 5.0f, 2.5f);
        QCOMPARE(sw_theta(&w), 5.0f);  // starts at phase 0
        for (int i = 0; i < 5; ++i)    // a quarter cycle at 2.5 Hz
            sw_advance(&w);
        QVERIFY(std::abs(sw_theta(&w) - 35.0f) < 1e-3f);
        // A new frequency keeps the phase: the next frame moves on at 2 Hz from a quarter turn.
        sw_set_wave(&w, 30.0f, 5.0f, 2.0f);
        QVERIFY(std::abs(sw_theta(&w) - 35.0f) < 1e-3f);
        sw_advance(&w);
        const double expected = 5.0 + 30.0 * std::sin(2.0 * M_PI * (0.25 + 2.0 * 0.02));
        QVERIFY2(std::abs(sw_theta(&w) - expected) < 1e-3, qPrintable(QString::number(sw_theta(&w))));
        // Ten minutes of frames at 1.4 Hz come back to the same phase (1.4 * 600 whole turns).
        sw_set_wave(&w, 60.0f, 0.0f, 1.4f);
        const uint32_t start = w.phase;
        for (int i = 0; i < 600 * 50; ++i)
            sw_advance(&w);
        const double turns_off = std::abs(static_cast<double>(static_cast<int32_t>(w.phase - start))) / 4294967296.0;
        QVERIFY2(turns_off < 1e-4, qPrintable(QString::number(turns_off)));
        // A hold or a stop ends the oscillation; the next wave starts from phase 0 again.
        sw_hold(&w, -12.0f);
        QCOMPARE(sw_theta(&w), -12.0f);
        sw_advance(&w);
        QCOMPARE(sw_theta(&w), -12.0f);
        sw_set_wave(&w, 20.0f, 0.0f, 1.0f);
        QCOMPARE(sw_theta(&w), 0.0f);
    }
};

QTEST_APPLESS_MAIN(TestLineProtocol)
#include "tst_line_protocol.moc"
