// Waveform, Welford statistics and the cycle averager on signals with known answers.
#include <QtTest>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "signal/cycle_averager.h"
#include "signal/running_stats.h"
#include "signal/waveform.h"

using namespace finlab;

class TestSignal : public QObject {
    Q_OBJECT
private slots:
    void waveformFollowsThePaperFormula()
    {
        TailOscillator osc;
        osc.setWaveform({60.0, 10.0, 1.4});
        QCOMPARE(osc.thetaDeg(), 10.0);
        osc.advance(0.25 / 1.4);  // a quarter cycle: the peak
        QVERIFY(std::abs(osc.thetaDeg() - 70.0) < 1e-12);
        osc.advance(0.5 / 1.4);  // the trough
        QVERIFY(std::abs(osc.thetaDeg() - (-50.0)) < 1e-12);
        QVERIFY(std::abs(osc.phaseCycles() - 0.75) < 1e-12);
    }

    void frequencyChangeKeepsPhaseContinuous()
    {
        TailOscillator osc;
        osc.setWaveform({30.0, 0.0, 1.0});
        osc.advance(0.1);
        const double before = osc.thetaDeg();
        osc.setWaveform({30.0, 0.0, 2.0});
        QCOMPARE(osc.thetaDeg(), before);  // no jump at the switch
        osc.advance(0.1);
        QVERIFY(std::abs(osc.phaseCycles() - 0.3) < 1e-12);  // 0.1 s at 1 Hz + 0.1 s at 2 Hz
    }

    void welfordMatchesTwoPassAndSurvivesALargeOffset()
    {
        std::mt19937_64 rng(7);
        std::normal_distribution<double> n(0.0, 1.0);
        std::vector<double> xs;
        RunningStats s;
        for (int i = 0; i < 10000; ++i) {
            xs.push_back(1e9 + n(rng));  // E[x^2] - mean^2 would lose every digit here
            s.add(xs.back());
        }
        double mean = 0;
        for (double x : xs) mean += (x - 1e9);
        mean = mean / xs.size() + 1e9;
        double ss = 0;
        for (double x : xs) ss += (x - mean) * (x - mean);
        const double sd = std::sqrt(ss / (xs.size() - 1));
        QVERIFY(std::abs(s.mean() - mean) < 1e-6);
        QVERIFY(std::abs(s.sd() - sd) < 1e-6);
        QVERIFY(std::abs(s.sd() - 1.0) < 0.05);
    }

    void averagerIsInvalidUntilAWholeCycle()
    {
        CycleAverager avg;
        const double f = 2.0, dt = 0.01;
        int k = 0;
        for (; k * dt * f < 1.0 - 1e-9; ++k) {
            avg.add(k * dt, k * dt * f, 3.0);
            QVERIFY(!avg.valid());
        }
        avg.add(k * dt, k * dt * f, 3.0);
        QVERIFY(avg.valid());
        QCOMPARE(avg.mean(), 3.0);
    }

    void averagerIsExactOnPiecewiseLinearSignals()
    {
        // A ramp x = 2 t: the mean over the last cycle [t - T, t] is 2 t - T, whatever T is and
        // wherever the samples fall (T = 1/1.4 s is not a multiple of 10 ms).
        CycleAverager avg;
        const double f = 1.4, dt = 0.01;
        for (int k = 0; k < 1000; ++k) {
            const double t = k * dt;
            avg.add(t, f * t, 2.0 * t);
            if (avg.valid())
                QVERIFY2(std::abs(avg.mean() - (2.0 * t - 1.0 / f)) < 1e-9, qPrintable(QString::number(t)));
        }
        QVERIFY(avg.valid());
    }

    void averagerRemovesTheFlappingRippleExactlyAtAnyFrequency()
    {
        // Mean + ripple at f and 2f, sampled at 100 Hz: the one-cycle mean is the mean.
        for (double f : {0.2, 1.4, 3.3, 7.7}) {
            CycleAverager avg;
            double worst = 0.0;
            for (int k = 0; k < 3000; ++k) {
                const double t = k * 0.01, ph = f * t;
                avg.add(t, ph, 0.5 + 2.0 * std::sin(2 * std::numbers::pi * ph) + std::cos(4 * std::numbers::pi * ph));
                if (avg.valid()) worst = std::max(worst, std::abs(avg.mean() - 0.5));
            }
            // Trapezoids on a sinusoid sampled n times a cycle: error ~ (pi/n)^2 of the ripple, bounded below.
            const double n = 100.0 / f;
            QVERIFY2(worst < 3.0 * 4.0 * std::pow(std::numbers::pi / n, 2) + 1e-12, qPrintable(QString("f=%1 worst=%2").arg(f).arg(worst)));
        }
    }

    void averagerStaysOneCycleLongWhenFrequencyChanges()
    {
        // 1 Hz for 3 s, then 2 Hz: after the switch the window shrinks to the new cycle, so a
        // ripple at the new frequency still averages out and the window holds 50 samples, not 100.
        CycleAverager avg;
        double phase = 0.0, t = 0.0;
        std::size_t widest = 0;
        for (int k = 0; k < 600; ++k) {
            const double f = t < 3.0 ? 1.0 : 2.0;
            avg.add(t, phase, 1.0 + std::sin(2 * std::numbers::pi * phase));
            widest = std::max(widest, avg.windowSize());
            if (t > 3.6) {
                QVERIFY(std::abs(avg.mean() - 1.0) < 0.01);
                QVERIFY(avg.windowSize() <= 52);
            }
            phase += f * 0.01;
            t += 0.01;
        }
        QVERIFY(widest <= 102);  // constant cost: each sample enters and leaves the window once
    }

    void averagerFallsBackToATimeWindowOnceTheTailStops()
    {
        // Flapping at 1 Hz for 3 s, then the tail is centred (the phase stops) for 5 s with a
        // constant force: the window is the last second of the still tail, not everything since a
        // cycle before the stop, and it does not grow.
        CycleAverager avg(1.0, 1.0);
        double phase = 0.0;
        std::size_t widest_still = 0;
        for (int k = 0; k <= 800; ++k) {
            const double t = k * 0.01;
            const bool flapping = t < 3.0;
            avg.add(t, phase, flapping ? 1.0 + std::sin(2 * std::numbers::pi * phase) : 2.0);
            if (flapping)
                phase += 0.01;
            if (t > 4.5) {
                QVERIFY(avg.valid());
                QVERIFY2(std::abs(avg.mean() - 2.0) < 1e-12, qPrintable(QString("t=%1 mean=%2").arg(t).arg(avg.mean())));
                widest_still = std::max(widest_still, avg.windowSize());
            }
        }
        QVERIFY2(widest_still <= 102, qPrintable(QString::number(widest_still)));
        // Flapping again: invalid until a whole new cycle is in the window, then that cycle's mean.
        int invalid = 0;
        for (int k = 801; k <= 1100; ++k) {
            avg.add(k * 0.01, phase, 1.0 + std::sin(2 * std::numbers::pi * phase));
            phase += 0.01;
            invalid += !avg.valid();
        }
        QVERIFY2(invalid >= 99 && invalid <= 101, qPrintable(QString::number(invalid)));
        QVERIFY(std::abs(avg.mean() - 1.0) < 1e-3);
    }

    void averagerFallsBackToATimeWindowWhenTheTailIsStill()
    {
        CycleAverager avg(1.0, 0.5);
        for (int k = 0; k <= 100; ++k)
            avg.add(k * 0.01, 0.0, k < 80 ? 0.0 : 1.0);
        QVERIFY(avg.valid());
        // The last 0.5 s is [0.5, 1.0]: 0 until 0.79, then a ramp to 1 at 0.80, then 1.
        QVERIFY(std::abs(avg.mean() - (0.2 + 0.005) / 0.5) < 1e-9);
        QVERIFY(avg.windowSize() <= 52);
    }

    void pairedChannelsGiveTheMeansOfEachChannelAlone()
    {
        // The pipeline averages forward and lateral as one pair: each lane must be, to the bit,
        // what an averager of that channel alone gives, through fill, flapping, a stop, a
        // restart, a reset and a slow stretch whose window outgrows its first run (which also
        // moves to its front many times over 9000 samples).
        CycleMeans<2> pair;
        CycleAverager a, b;
        double phase = 0.0;
        for (int k = 0; k < 9000; ++k) {
            const double t = k * 0.01, xa = std::sin(0.37 * k), xb = 1.0 + std::cos(0.11 * k);
            if (k == 3000) {
                pair.reset();
                a.reset();
                b.reset();
            }
            pair.add(t, phase, CycleMeans<2>::Lanes{xa, xb});
            a.add(t, phase, xa);
            b.add(t, phase, xb);
            QCOMPARE(pair.valid(), a.valid());
            if (a.valid()) {
                QVERIFY2(pair.mean(0) == a.mean() && pair.mean(1) == b.mean(), qPrintable(QString::number(k)));
            } else {
                QVERIFY(std::isnan(pair.mean(0)) && std::isnan(pair.mean(1)) && std::isnan(a.mean()));
            }
            if (k < 1500 || k > 2500)
                phase += (k < 4000 ? 1.4 : 0.08) * 0.01;  // 0.08 Hz: a 1250-point window
        }
        QVERIFY(pair.windowSize() > 1200);  // longer than the first run of 1023 points
    }

    void aCycleLongerThanTheBufferIsNeverWhole()
    {
        // A 100-point buffer and a 200-sample cycle (0.5 Hz at 100 Hz): the window never holds
        // a whole cycle, so the mean stays NaN rather than covering part of one. At 2 Hz (50
        // samples) it is whole again, and the same as an averager with the default buffer.
        CycleAverager small(1.0, 1.0, 100), roomy;
        double phase = 0.0;
        int valid_at_slow = 0, first_valid_fast = -1;
        for (int k = 0; k < 2000; ++k) {
            const double t = k * 0.01, x = 1.0 + std::sin(2 * std::numbers::pi * phase) + 0.001 * k;
            small.add(t, phase, x);
            roomy.add(t, phase, x);
            QVERIFY(small.windowSize() <= 100);
            if (k < 1000) {
                valid_at_slow += small.valid() ? 1 : 0;
                QVERIFY(std::isnan(small.mean()));
                QCOMPARE(roomy.valid(), k >= 200);
            } else if (small.valid()) {
                if (first_valid_fast < 0)
                    first_valid_fast = k;
                // The same window: the same means, to rounding (the integrals are taken from
                // the front point whenever a window moves, and the two move at different times).
                QVERIFY2(std::abs(small.mean() - roomy.mean()) <= 1e-13, qPrintable(QString::number(k)));
            }
            phase += (k < 1000 ? 0.5 : 2.0) * 0.01;
        }
        QCOMPARE(valid_at_slow, 0);
        // Whole once the window spans one 2 Hz cycle after the change (50 samples), not later.
        QVERIFY2(first_valid_fast >= 1000 && first_valid_fast <= 1051, qPrintable(QString::number(first_valid_fast)));
        QVERIFY(small.valid());

        // The default buffer (65 535 points) holds five 0.2 Hz cycles at 100 Hz (2500 points),
        // and a cycle of 10 min, not one of 11 min. On a ramp the mean over the last 600 s is
        // the time 300 s ago, exactly for a piecewise-linear signal.
        CycleAverager five_cycles(5.0), at_10min, at_11min;
        for (int k = 0; k < 70000; ++k) {
            const double t = k * 0.01;
            five_cycles.add(t, 0.2 * t, t);
            at_10min.add(t, t / 600.0, t);
            at_11min.add(t, t / 660.0, t);
            QCOMPARE(at_10min.valid(), k >= 60000);
            QVERIFY(!at_11min.valid());
        }
        QVERIFY(five_cycles.valid() && at_10min.valid());
        QVERIFY2(std::abs(at_10min.mean() - (69999 * 0.01 - 300.0)) < 1e-9, qPrintable(QString::number(at_10min.mean(), 'g', 17)));
        QVERIFY(std::abs(five_cycles.mean() - (69999 * 0.01 - 12.5)) < 1e-9);

        // A still tail's time window longer than the buffer (5 s, 500 samples, in 100 points)
        // is never whole either; a 0.5 s one is, and is the mean of the last 0.5 s of a ramp.
        CycleAverager still_long(1.0, 5.0, 100), still_short(1.0, 0.5, 100);
        for (int k = 0; k < 1500; ++k) {
            const double t = k * 0.01;
            still_long.add(t, 0.0, t);
            still_short.add(t, 0.0, t);
            QVERIFY(!still_long.valid() && still_long.windowSize() <= 100);
            QCOMPARE(still_short.valid(), k >= 50);
        }
        QVERIFY(std::abs(still_short.mean() - (1499 * 0.01 - 0.25)) < 1e-9);

        // A buffer asked for fewer than 4 points has 4: a cycle of two samples (50 Hz at
        // 100 Hz, three points) is whole, one of four samples (five points) never.
        CycleAverager tiny_fast(1.0, 1.0, 0), tiny_slow(1.0, 1.0, 0);
        for (int k = 0; k < 100; ++k) {
            const double t = k * 0.01;
            tiny_fast.add(t, 50.0 * t, t);
            tiny_slow.add(t, 25.0 * t, t);
            QVERIFY(tiny_fast.windowSize() <= 4 && tiny_slow.windowSize() <= 4);
            QVERIFY(!tiny_slow.valid());
        }
        QVERIFY(tiny_fast.valid());
        QVERIFY(std::abs(tiny_fast.mean() - (99 * 0.01 - 0.01)) < 1e-12);
    }

    // Times and integrals grow over a long session; the means must not lose digits to that.
    // The width is a difference of close times, so at t = 1e5 and 1e6 s a constant's cycle mean
    // (flapping, then still) is the constant to within 1e-12 (computed from the edge's absolute
    // time it was off by 6e-12 and 5e-11). The integrals are taken from the window's front point
    // each time the window moves, so after 1e6 s of samples (5 s apart, 100 a cycle) the mean is
    // within 1e-13 (summed since the first sample, they made it 2e-12).
    void aConstantsMeanKeepsItsDigitsOverALongSession()
    {
        for (const double t0 : {0.0, 1e5, 1e6}) {
            CycleMeans<2> means;
            double worst = 0.0;
            for (int k = 0; k < 4000; ++k) {
                const double t = t0 + k * 0.01;
                const bool flapping = k < 3000;
                means.add(t, flapping ? 1.4 * t : 1.4 * (t0 + 29.99), CycleMeans<2>::Lanes{0.7, -0.3});
                if (means.valid())
                    worst = std::max({worst, std::abs(means.mean(0) - 0.7), std::abs(means.mean(1) + 0.3)});
            }
            QVERIFY(means.valid());
            QVERIFY2(worst <= 1e-12, qPrintable(QString("t0 = %1 s: off by %2").arg(t0).arg(worst)));
        }
        CycleMeans<2> session;
        double worst = 0.0;
        for (int k = 0; k < 200000; ++k) {
            const double t = k * 5.0 + 0.37 * std::sin(0.7 * k);  // uneven steps: sums that round
            session.add(t, 0.002 * t, CycleMeans<2>::Lanes{0.7, -0.3});
            if (k >= 190000)
                worst = std::max({worst, std::abs(session.mean(0) - 0.7), std::abs(session.mean(1) + 0.3)});
        }
        QVERIFY2(worst <= 1e-13, qPrintable(QString("after 1e6 s: off by %1").arg(worst)));
    }

    void averagerIsExactWhereTheEdgeMeetsASampleAndBelowPhaseZero()
    {
        // A ramp x = 2 t: the mean over the last cycle [t - T, t] is 2 t - T, valid from the
        // first sample a whole cycle after the first. The phases start below zero, at zero or
        // above it, and cross it; at 2 Hz sampled every 1/128 s the phase steps by 1/64 exactly,
        // so with the offsets that are multiples of 1/64 the window's edge falls exactly on a
        // sample at every sample.
        struct Case {
            double f, dt;
            int first_whole;  // the first sample with a whole cycle behind it
        };
        for (const Case& c : {Case{2.0, 1.0 / 128, 64}, Case{1.4, 0.01, 72}}) {
            for (double phase0 : {0.0, -2.25, -0.75, -1.0, 0.3}) {
                CycleAverager avg;
                for (int k = 0; k < 1000; ++k) {
                    const double t = k * c.dt;
                    avg.add(t, phase0 + c.f * t, 2.0 * t);
                    const QString where = QString("f=%1 phase0=%2 k=%3").arg(c.f).arg(phase0).arg(k);
                    QVERIFY2(avg.valid() == (k >= c.first_whole), qPrintable(where));
                    if (avg.valid())
                        QVERIFY2(std::abs(avg.mean() - (2.0 * t - 1.0 / c.f)) < 1e-12, qPrintable(where));
                }
            }
        }
    }

    void averagerUsesTheTimeWindowWhenCyclesOrPhasesCannotMakeOne()
    {
        // cycles <= 0, or a phase that is infinite or NaN (of either sign): the window is the
        // fallback time window, the same to the bit as for a tail that stands still.
        constexpr double kInf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        CycleAverager still(1.0, 0.5), zero_cycles(0.0, 0.5), negative_cycles(-1.0, 0.5), infinite(1.0, 0.5),
            not_a_number(1.0, 0.5), negative_nan(1.0, 0.5);
        for (int k = 0; k < 400; ++k) {
            const double t = k * 0.01, ph = 1.4 * t, x = std::sin(2 * std::numbers::pi * ph) + 0.01 * k;
            still.add(t, 0.0, x);
            zero_cycles.add(t, ph, x);
            negative_cycles.add(t, ph, x);
            infinite.add(t, kInf, x);
            not_a_number.add(t, nan, x);
            negative_nan.add(t, -nan, x);
            const QString where = QString::number(k);
            for (const CycleAverager* a : {&zero_cycles, &negative_cycles, &infinite, &not_a_number, &negative_nan}) {
                QVERIFY2(a->valid() == still.valid(), qPrintable(where));
                if (still.valid())
                    QVERIFY2(a->mean() == still.mean(), qPrintable(where));
            }
        }
        QVERIFY(still.valid());
    }

    void averagerIgnoresTimesThatCarryNoWidth()
    {
        // A NaN, repeated or earlier time is dropped: the means go on as if it never came, and a
        // NaN first time does not hold the window back.
        CycleAverager clean, noisy;
        noisy.add(std::numeric_limits<double>::quiet_NaN(), 0.0, 5.0);
        for (int k = 0; k < 500; ++k) {
            const double t = k * 0.01, ph = 1.4 * t, x = std::sin(2 * std::numbers::pi * ph);
            clean.add(t, ph, x);
            noisy.add(t, ph, x);
            if (k % 7 == 3) {
                noisy.add(std::numeric_limits<double>::quiet_NaN(), ph, 100.0);
                noisy.add(t, ph, -100.0);
                noisy.add(t - 0.005, ph, 100.0);
            }
            QCOMPARE(noisy.valid(), clean.valid());
            if (clean.valid())
                QVERIFY2(noisy.mean() == clean.mean(), qPrintable(QString::number(k)));
        }
        QVERIFY(clean.valid());
    }

    void aCopiedAveragerGoesOnByItself()
    {
        // The window is held by pointers into the averager's own buffer: a copy and an
        // assignment must each go on in a buffer of their own, whatever the original is fed
        // after, and after it is gone. Each is checked against an averager fed the same samples
        // from the start.
        auto feed = [](CycleAverager& avg, int k, double amplitude) {  // 0.3 Hz: a 334-point window
            const double t = k * 0.01;
            avg.add(t, 0.3 * t, 2.0 + amplitude * std::cos(2 * std::numbers::pi * 0.3 * t) + 0.01 * k * amplitude);
        };
        auto original = std::make_unique<CycleAverager>();
        CycleAverager same_as_copy, same_as_assigned;
        for (int k = 0; k < 1300; ++k) {
            feed(*original, k, 1.0);
            feed(same_as_copy, k, 1.0);
            feed(same_as_assigned, k, 1.0);
        }
        CycleAverager copy(*original);
        CycleAverager assigned(1.0, 1.0, 100);  // a buffer of another size, replaced by the original's
        assigned = *original;
        for (int k = 1300; k < 2100; ++k) {
            if (k == 1700)
                original.reset();
            if (original)
                feed(*original, k, 7.0);
            feed(copy, k, 1.0);
            feed(same_as_copy, k, 1.0);
            feed(assigned, k, -3.0);
            feed(same_as_assigned, k, -3.0);
            QVERIFY2(copy.mean() == same_as_copy.mean() && assigned.mean() == same_as_assigned.mean(), qPrintable(QString::number(k)));
        }
        QCOMPARE(copy.windowSize(), same_as_copy.windowSize());
        QCOMPARE(assigned.windowSize(), same_as_assigned.windowSize());
        QVERIFY(copy.windowSize() > 300);  // copied after its window had moved to the front (1023 points)
    }
};

QTEST_APPLESS_MAIN(TestSignal)
#include "tst_signal.moc"
