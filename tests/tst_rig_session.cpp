// RigSession runs experiments on its acquisition thread: the experiment's samples reach the
// history as they are read, the tail is the experiment's while it runs (the window's commands
// are refused), Stop aborts it, and the tail is centred when it ends, however it ends.
#include <QSignalSpy>
#include <QtTest>
#include <atomic>

#include "rig/sim/sim_rig.h"
#include "session/rig_session.h"
#include "support/analysis_sessions.h"

using namespace finlab;
using namespace finlab::testing;

namespace {
// Flaps at 40 deg / 1 Hz for `seconds` of rig time, or until asked to stop.
ExperimentJob flapFor(Rig** rig_out, double seconds, std::atomic<int>* samples_seen)
{
    return [=](AcquisitionLoop& loop, const std::atomic<bool>& stop, QString* error) {
        Rig* rig = *rig_out;
        TailWaveform w;
        w.a_deg = 40.0;
        w.f_hz = 1.0;
        if (!rig->setWaveform(w, error))
            return false;
        double t0 = -1.0;
        return loop.runUntil(
            [&](const ProcessedSample& s) {
                if (t0 < 0.0)
                    t0 = s.raw.t_s;
                ++*samples_seen;
                return stop.load() || s.raw.t_s - t0 >= seconds;
            },
            error);
    };
}
}  // namespace

class TestRigSession : public QObject {
    Q_OBJECT
private:
    // The rig the session built, captured by the factory so a job can command it.
    Rig* rig_ = nullptr;

    RigFactory capturingFactory()
    {
        return [this](const RigSpec& spec, const SimRigConfig& sim, QString* error) {
            auto rig = simFactory()(spec, sim, error);
            rig_ = rig.get();
            return rig;
        };
    }

private slots:
    void anExperimentsSamplesReachTheHistoryAndTheTailIsCentredAfter()
    {
        RigSession session(capturingFactory());
        QString error;
        SimRigConfig sim;  // virtual time
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.5), qPrintable(error));
        QTRY_VERIFY(!session.isTaring());
        std::atomic<int> seen{0};
        QSignalSpy finished(&session, &RigSession::experimentFinished);
        QVERIFY2(session.startExperiment(flapFor(&rig_, 30.0, &seen), &error), qPrintable(error));
        QVERIFY(session.isExperimentRunning());
        // The tail belongs to the experiment while it runs.
        TailWaveform w;
        w.a_deg = 20.0;
        w.f_hz = 1.0;
        QVERIFY(!session.setWaveform(w, &error));
        QVERIFY2(error.contains("experiment"), qPrintable(error));
        QVERIFY(!session.startExperiment(flapFor(&rig_, 1.0, &seen), &error));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QVERIFY(!session.isExperimentRunning());
        QVERIFY(seen.load() >= 3000);  // 30 s at 100 Hz
        // Every sample of the experiment is in the history, and it shows the flapping.
        QTRY_VERIFY(session.history().rows() >= static_cast<std::size_t>(seen.load()));
        auto* sim_rig = dynamic_cast<SimRig*>(rig_);
        QVERIFY(sim_rig);
        // Centred at the end: the samples after it command theta = 0.
        const std::size_t rows_at_end = session.history().rows();
        QTRY_VERIFY(session.history().rows() > rows_at_end + 50);
        const auto& theta = session.history().values(session.history().column("theta_deg"));
        QCOMPARE(theta.back(), 0.0);
        session.disconnectRig();
    }

    void stopAbortsARunningExperimentAndCentres()
    {
        RigSession session(capturingFactory());
        QString error;
        SimRigConfig sim;
        sim.speed = 1.0;  // real time: the experiment would take an hour
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        std::atomic<int> seen{0};
        QSignalSpy finished(&session, &RigSession::experimentFinished);
        QVERIFY(session.startExperiment(flapFor(&rig_, 3600.0, &seen), &error));
        QTRY_VERIFY(seen.load() > 20);
        session.stop();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
        QVERIFY(!session.isExperimentRunning());
        QTRY_VERIFY(session.history().rows() > static_cast<std::size_t>(seen.load()) + 5);
        const auto& theta = session.history().values(session.history().column("theta_deg"));
        QCOMPARE(theta.back(), 0.0);
        // The window commands the tail again.
        TailWaveform w;
        w.a_deg = 20.0;
        w.f_hz = 1.0;
        QVERIFY2(session.setWaveform(w, &error), qPrintable(error));
        session.disconnectRig();
    }

    void disconnectingEndsARunningExperiment()
    {
        RigSession session(capturingFactory());
        QString error;
        SimRigConfig sim;
        sim.speed = 1.0;
        QVERIFY(session.connectRig(RigSpec{}, sim, &error, 0.0));
        std::atomic<int> seen{0};
        QSignalSpy finished(&session, &RigSession::experimentFinished);
        QVERIFY(session.startExperiment(flapFor(&rig_, 3600.0, &seen), &error));
        QTRY_VERIFY(seen.load() > 5);
        session.disconnectRig();
        QCOMPARE(finished.count(), 1);
        QVERIFY(!session.isExperimentRunning());
        QVERIFY(!session.startExperiment(flapFor(&rig_, 1.0, &seen), &error));
        QVERIFY2(error.contains("no rig"), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestRigSession)
#include "tst_rig_session.moc"
