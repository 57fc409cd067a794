// RigSession runs experiments on its acquisition thread: the experiment's samples reach the
// history as they are read, the tail is the experiment's while it runs (the window's commands
// are refused), Stop aborts it, and the tail is centred when it ends, however it ends.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <thread>

#include "experiments/session_metadata.h"
#include "experiments/sweep_job.h"
#include "experiments/sweep_session.h"
#include "rig/sim/sim_rig.h"
#include "session/acquisition_thread.h"
#include "session/rig_session.h"
#include "support/analysis_sessions.h"
#include "support/outage_rig.h"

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

constexpr double kNever = std::numeric_limits<double>::infinity();  // an OutageRig armed by loseAfterTareStarts()

// A sweep of two tests (a = 20 and 30 deg at 2 Hz, about 2.5 s of rig time each) that tares for
// `tare_s` first, run on a session's acquisition thread as the sweep wizard runs it.
struct SessionSweep {
    explicit SessionSweep(double tare_s)
    {
        plan.a = {20, 30, 10};
        plan.b = {0, 0, 10};
        plan.f = {2.0, 2.0, 0.2};
        plan.cycles_per_test = 2;
        plan.settling_cycles = 2;
        plan.min_settling_s = 1.0;
        QString error;
        if (!sweep.create(dir.filePath("sweep"), sweepSessionMetadata({}, {}, plan, tare_s), &error))
            qFatal("%s", qPrintable(error));
        job = std::make_shared<SweepJob>(sweep, plan, SweepJobOptions{tare_s, false, false});
    }
    bool start(RigSession& session, QString* error)
    {
        auto j = job;
        return session.startExperiment(
            [j](AcquisitionLoop& loop, const std::atomic<bool>& stop, QString* why) { return j->run(loop, &stop, why); },
            error);
    }
    SweepPlan plan;
    QTemporaryDir dir;
    SweepSession sweep;
    std::shared_ptr<SweepJob> job;
};

// A session on an OutageRig (lost when loseAfterTareStarts() says, for `failed_reads` reads or until
// release()), connected at four times real time without a tare.
struct OutageSession {
    explicit OutageSession(int failed_reads)
        : session([this, failed_reads](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
              auto r = std::make_unique<OutageRig>(sim, kNever, failed_reads);
              rig = r.get();
              return r;
          })
    {
    }
    bool connect(QString* error)
    {
        SimRigConfig sim;
        sim.speed = 4.0;
        return session.connectRig(RigSpec{}, sim, error, 0.0);
    }
    OutageRig* rig = nullptr;
    RigSession session;
};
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

    void aLostSensorIsWaitedOutWithTheTailStopped()
    {
        OutageRig* rig = nullptr;
        RigSession session([&](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            auto r = std::make_unique<OutageRig>(sim, 1.0, 1000000);
            rig = r.get();
            return r;
        });
        QString error;
        SimRigConfig sim;
        sim.speed = 4.0;
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        TailWaveform w;
        w.a_deg = 30.0;
        w.f_hz = 1.5;
        QVERIFY2(session.setWaveform(w, &error), qPrintable(error));
        QSignalSpy outage(&session, &RigSession::outageChanged);
        QSignalSpy failed(&session, &RigSession::failed);
        QTRY_COMPARE_WITH_TIMEOUT(outage.count(), 1, 10000);
        QCOMPARE(outage.at(0).at(0).toBool(), true);
        QVERIFY2(outage.at(0).at(1).toString().contains("lost"), qPrintable(outage.at(0).at(1).toString()));
        QVERIFY(session.isInOutage());
        QVERIFY(!session.isFlapping());
        QVERIFY(!session.health().connected);
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        const std::size_t rows_at_loss = session.history().rows();
        // Nothing may flap unobserved: the window's commands and experiments wait for the sensor.
        QVERIFY(!session.setWaveform(w, &error));
        QVERIFY2(error.contains("lost a device"), qPrintable(error));
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        std::atomic<int> seen{0};
        QVERIFY(!session.startExperiment(flapFor(&rig_, 1.0, &seen), &error));
        QVERIFY2(error.contains("lost a device"), qPrintable(error));
        rig->release();

        // Samples flow again: the session is still connected, the history goes on, the tail
        // stays centred, and the cycle means start again rather than spanning the outage.
        QTRY_COMPARE_WITH_TIMEOUT(outage.count(), 2, 10000);
        QCOMPARE(outage.at(1).at(0).toBool(), false);
        QVERIFY(!session.isInOutage());
        QVERIFY(session.isConnected());
        QTRY_VERIFY(session.history().rows() > rows_at_loss + 50);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(session.health().sensor_losses, quint64(1));
        QVERIFY(session.health().connected);
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        const PlotHistory& h = session.history();
        QVERIFY(std::isnan(h.values(h.column("forward_cycle_N"))[rows_at_loss]));
        QVERIFY(!std::isnan(h.values(h.column("forward_cycle_N"))[rows_at_loss - 1]));
        // The window commands the tail again.
        QVERIFY2(session.setWaveform(w, &error), qPrintable(error));
        QCOMPARE(rig->amplitudeDeg(), 30.0);
        session.disconnectRig();
        QCOMPARE(failed.count(), 0);
    }

    void aSensorLostDuringTheTareIsWaitedOutAndTheTareStartsAgain()
    {
        OutageRig* rig = nullptr;
        RigSession session([&](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            auto r = std::make_unique<OutageRig>(sim, 0.5, 30);  // lost 0.5 s into the 2 s tare
            rig = r.get();
            return r;
        });
        QSignalSpy tared(&session, &RigSession::tareFinished);
        QSignalSpy outage(&session, &RigSession::outageChanged);
        QSignalSpy failed(&session, &RigSession::failed);
        QString error;
        SimRigConfig sim;
        sim.speed = 2.0;  // a read holds what came due since the last: the tare spans several
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 2.0), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(tared.count(), 1, 10000);
        QVERIFY2(tared.at(0).at(0).toBool(), qPrintable(tared.at(0).at(1).toString()));
        QCOMPARE(outage.count(), 2);  // lost, then back: the operator was told both
        QCOMPARE(outage.at(0).at(0).toBool(), true);
        QCOMPARE(outage.at(1).at(0).toBool(), false);
        QCOMPARE(rig->health().sensor_losses, quint64(1));
        QVERIFY(session.isConnected());
        QVERIFY(!session.isTaring());
        QVERIFY(session.tareOffsets().valid);
        // The tare started again after the outage and took its 2 s: the history starts with the
        // first read after the outage (the samples that ended the wait, all handed out), then
        // skips the new tare's 2 s, which no consumer sees.
        const PlotHistory& h = session.history();
        QTRY_VERIFY(h.rows() > 0 && h.values(h.column("t_s")).back() - h.values(h.column("t_s")).front() > 2.5);
        const auto& t = h.values(h.column("t_s"));
        std::size_t first_after = 1;  // the first sample after the tare
        while (first_after < t.size() && t[first_after] - t[first_after - 1] < 1.0)
            ++first_after;
        QVERIFY(first_after < t.size());
        QVERIFY2(t[0] >= 0.5 && t[first_after] - t[first_after - 1] >= 2.0 - 0.011,
                 qPrintable(QString("%1 .. %2, %3").arg(t[0]).arg(t[first_after - 1]).arg(t[first_after])));
        QCOMPARE(failed.count(), 0);
        session.disconnectRig();
        QCOMPARE(failed.count(), 0);
    }

    void aTareThatAnOutageInterruptsLeavesTheTailCentred()
    {
        OutageRig* rig = nullptr;
        RigSession session([&](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            auto r = std::make_unique<OutageRig>(sim, 3.0, 30);  // lost 3 s in: during the tare below
            rig = r.get();
            return r;
        });
        QString error;
        SimRigConfig sim;
        sim.speed = 2.0;
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        TailWaveform w;
        w.a_deg = 30.0;
        w.f_hz = 1.5;
        QVERIFY2(session.setWaveform(w, &error), qPrintable(error));
        // The 2 s tare must start between 1 s and 3 s of rig time to take in the loss at 3 s.
        QTRY_VERIFY(session.history().rows() > 0 && session.history().values(session.history().column("t_s")).back() >= 1.2);
        QVERIFY(session.history().values(session.history().column("t_s")).back() < 2.5);
        QSignalSpy tared(&session, &RigSession::tareFinished);
        QSignalSpy outage(&session, &RigSession::outageChanged);
        session.tare(2.0);  // a tare while flapping flaps again after it, unless an outage came between
        QTRY_COMPARE_WITH_TIMEOUT(tared.count(), 1, 10000);
        QVERIFY(tared.at(0).at(0).toBool());
        QCOMPARE(outage.count(), 2);
        QVERIFY(!session.isFlapping());
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        session.disconnectRig();
    }

    void anOutageLongerThanTwoMinutesOfReadsFailsTheSession()
    {
        RigSession session([](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            return std::make_unique<OutageRig>(sim, 0.5, AcquisitionThread::kOutagePatienceReads + 1);
        });
        QString error;
        SimRigConfig sim;
        sim.speed = 4.0;
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        QSignalSpy failed(&session, &RigSession::failed);
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 20000);
        QVERIFY2(failed.at(0).at(0).toString().contains("gave up after 121 failed reads"),
                 qPrintable(failed.at(0).at(0).toString()));
        QVERIFY(!session.isConnected());
    }

    void disconnectingDuringAnOutageIsNoFailure()
    {
        RigSession session([](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            return std::make_unique<OutageRig>(sim, 0.5, 1000000);
        });
        QString error;
        SimRigConfig sim;
        sim.speed = 4.0;
        QVERIFY2(session.connectRig(RigSpec{}, sim, &error, 0.0), qPrintable(error));
        QSignalSpy outage(&session, &RigSession::outageChanged);
        QSignalSpy failed(&session, &RigSession::failed);
        QTRY_COMPARE_WITH_TIMEOUT(outage.count(), 1, 10000);
        session.disconnectRig();
        QVERIFY(!session.isConnected());
        QCoreApplication::processEvents();
        QCOMPARE(failed.count(), 0);
    }

    // The loop's observer hears that the device is back even when the run that noticed the
    // outage ended during it (stopped, as an Abort does) and a later run or a tare reads next:
    // otherwise the window would stay "in an outage" and refuse to flap.
    void theObserverHearsTheDeviceIsBackWhicheverRunReadsNext()
    {
        for (const bool tare_next : {false, true}) {
            SimRigConfig config;  // virtual time
            OutageRig rig(config, 1.0, 1000000);
            QString error;
            QVERIFY2(rig.open(&error), qPrintable(error));
            AcquisitionPipeline pipeline;
            AcquisitionLoop loop(rig, pipeline);
            QList<bool> told;
            loop.setOutageObserver([&](bool lost, const QString&) { told.append(lost); });
            std::atomic<bool> stop{false};
            OutageHandling wait;
            wait.patience_reads = 100;
            wait.stop = &stop;
            wait.lost = [&](const QString&) { stop = true; };  // Abort pressed as it is noticed
            loop.setOutageHandling(wait);
            QVERIFY(!loop.runUntil([](const ProcessedSample&) { return false; }, &error));
            QVERIFY2(error.contains("stopped while waiting"), qPrintable(error));
            QCOMPARE(told, QList<bool>{true});
            loop.setOutageHandling({});
            rig.release();  // back before anyone reads again
            if (tare_next)
                QVERIFY2(loop.tare(0.5, &error), qPrintable(error));
            else
                QVERIFY2(loop.runUntil([](const ProcessedSample&) { return true; }, &error), qPrintable(error));
            QCOMPARE(told, (QList<bool>{true, false}));
        }
    }

    // A sweep rides an outage out with its own handling (the test in progress is run again), and
    // the window hears of it as of one outside an experiment: the status bar and the refusal to
    // flap rely on it. No cycle mean spans the outage.
    void aSweepRidesOutAnOutageAndTheWindowHearsOfIt()
    {
        OutageSession fixture(1000000);
        RigSession& session = fixture.session;
        QString error;
        QVERIFY2(fixture.connect(&error), qPrintable(error));
        OutageRig* rig = fixture.rig;
        QSignalSpy outage(&session, &RigSession::outageChanged);
        QSignalSpy finished(&session, &RigSession::experimentFinished);
        SessionSweep sweep(1.0);
        rig->loseAfterTareStarts(2.0);  // the 1 s tare, then during the first test
        QVERIFY2(sweep.start(session, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(outage.count(), 1, 10000);
        QCOMPARE(outage.at(0).at(0).toBool(), true);
        QVERIFY2(outage.at(0).at(1).toString().contains("lost"), qPrintable(outage.at(0).at(1).toString()));
        QVERIFY(session.isInOutage());
        QCOMPARE(rig->amplitudeDeg(), 0.0);  // the rig stopped the tail
        QCOMPARE(finished.count(), 0);       // waiting, not failed
        const std::size_t rows_at_loss = session.history().rows();
        rig->release();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        QCOMPARE(sweep.job->outcome(), SweepJob::Outcome::Completed);
        QCOMPARE(outage.count(), 2);
        QCOMPARE(outage.at(1).at(0).toBool(), false);
        QVERIFY(!session.isInOutage());
        // Both tests, each once, in order: the interrupted one was run again.
        QCOMPARE(sweep.sweep.completed().size(), std::size_t(2));
        QCOMPARE(sweep.sweep.completed()[0].waveform.a_deg, 20.0);
        QCOMPARE(sweep.sweep.completed()[1].waveform.a_deg, 30.0);
        QCOMPARE(rig->health().sensor_losses, quint64(1));
        const PlotHistory& h = session.history();
        QTRY_VERIFY(h.rows() > rows_at_loss);
        QVERIFY(!std::isnan(h.values(h.column("forward_cycle_N"))[rows_at_loss - 1]));
        QVERIFY(std::isnan(h.values(h.column("forward_cycle_N"))[rows_at_loss]));
        QCOMPARE(rig->amplitudeDeg(), 0.0);
        session.disconnectRig();
    }

    // The sweep's own tare (the wizard's and finlab sweep's) waits a lost sensor out as well,
    // and is taken again; before, it failed the sweep.
    void aSweepsTareWaitsOutALostSensor()
    {
        OutageSession fixture(30);
        RigSession& session = fixture.session;
        QString error;
        QVERIFY2(fixture.connect(&error), qPrintable(error));
        OutageRig* rig = fixture.rig;
        QSignalSpy outage(&session, &RigSession::outageChanged);
        QSignalSpy finished(&session, &RigSession::experimentFinished);
        SessionSweep sweep(2.0);
        rig->loseAfterTareStarts(0.6);  // during the 2 s tare
        QVERIFY2(sweep.start(session, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        QCOMPARE(sweep.job->outcome(), SweepJob::Outcome::Completed);
        QCOMPARE(outage.count(), 2);
        QCOMPARE(rig->health().sensor_losses, quint64(1));
        QCOMPARE(sweep.sweep.completed().size(), std::size_t(2));
        session.disconnectRig();
    }

    // Abort while the sweep waits for a lost sensor ends it at the next failed read, as an abort
    // (the tests so far kept, resumable), not after the two minutes of patience.
    void abortingASweepWhileTheSensorIsOutEndsItAtOnce()
    {
        for (const double lose_after_s : {0.5, 2.0}) {  // during the 1 s tare, during the first test
            OutageSession fixture(1000000);
            RigSession& session = fixture.session;
            QString error;
            QVERIFY2(fixture.connect(&error), qPrintable(error));
            OutageRig* rig = fixture.rig;
            QSignalSpy outage(&session, &RigSession::outageChanged);
            QSignalSpy finished(&session, &RigSession::experimentFinished);
            SessionSweep sweep(1.0);
            rig->loseAfterTareStarts(lose_after_s);
            QVERIFY2(sweep.start(session, &error), qPrintable(error));
            QTRY_COMPARE_WITH_TIMEOUT(outage.count(), 1, 10000);
            QElapsedTimer wait;
            wait.start();
            session.abortExperiment();
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
            QVERIFY2(wait.elapsed() < 2000, qPrintable(QString::number(wait.elapsed())));
            rig->release();
            QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
            QCOMPARE(sweep.job->outcome(), SweepJob::Outcome::Interrupted);
            QVERIFY(sweep.sweep.completed().empty());
            QCOMPARE(rig->amplitudeDeg(), 0.0);
            session.disconnectRig();
        }
    }

    // Abort during a sweep's tare ends it at once too (at the next read), as an interruption with
    // nothing measured, not when the tare would have ended.
    void abortingASweepInItsTareEndsItAtOnce()
    {
        OutageSession fixture(0);  // never lost
        RigSession& session = fixture.session;
        QString error;
        QVERIFY2(fixture.connect(&error), qPrintable(error));
        QSignalSpy finished(&session, &RigSession::experimentFinished);
        SessionSweep sweep(40.0);  // 10 s at four times real time
        QVERIFY2(sweep.start(session, &error), qPrintable(error));
        QTest::qWait(300);
        QVERIFY(finished.isEmpty());
        QElapsedTimer wait;
        wait.start();
        session.abortExperiment();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 15000);
        QVERIFY2(wait.elapsed() < 2000, qPrintable(QString::number(wait.elapsed())));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        QCOMPARE(sweep.job->outcome(), SweepJob::Outcome::Interrupted);
        QVERIFY(sweep.sweep.completed().empty());
        QCOMPARE(fixture.rig->amplitudeDeg(), 0.0);
        session.disconnectRig();
    }
};

QTEST_GUILESS_MAIN(TestRigSession)
#include "tst_rig_session.moc"
