// Limits never crossed from the GUI: random operator sequences on the main window (spin boxes and
// sliders anywhere in their ranges, at and across the coupled limits, Start/Apply, F5, Stop, Esc,
// tare, speed changes) never make the session ask the rig for a waveform outside its limits. The
// rig the window connects is wrapped in LimitCheckingRig, which records what it is asked. Fixed
// seeds: a failure reproduces.
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "language.h"
#include "main_window.h"
#include "rig/sim/sim_rig.h"
#include "tail_panel.h"
#include "tst_reliability_support.h"
#include "support/find_widget.h"
#include "support/forwarding_rig.h"

using namespace finlab;
using namespace finlab::testing;
using namespace finlab::ui;
using finlab::reliability::LimitCheckingRig;

namespace {
// The session owns the rig it is given; the checker needs the simulator to outlive it. Both are
// held by a base constructed before the forwarding one that hands every call to the checker.
struct SimAndChecker {
    explicit SimAndChecker(const SimRigConfig& c) : sim(c), check(sim) {}
    SimRig sim;
    LimitCheckingRig check;
};

class CheckedSimRig final : private SimAndChecker, public ForwardingRig {
public:
    explicit CheckedSimRig(const SimRigConfig& c) : SimAndChecker(c), ForwardingRig(static_cast<Rig&>(check)) {}
    const LimitCheckingRig& checker() const { return check; }
};

}  // namespace

class TestGuiLimits : public QObject {
    Q_OBJECT
private slots:
    void randomOperatorSequencesNeverAskForAWaveformOutsideTheLimits()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("finlab.ini"), QSettings::IniFormat);
        settings.setValue("language", "en");
        Language language;
        CheckedSimRig* rig = nullptr;
        RigFactory factory = [&rig](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            auto r = std::make_unique<CheckedSimRig>(sim);
            rig = r.get();
            return r;
        };
        MainWindow w(factory, &settings, &language);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        child<QComboBox>(&w, "simSpeed")->setCurrentIndex(2);  // x20
        QTest::mouseClick(child<QPushButton>(&w, "connectButton"), Qt::LeftButton);
        QVERIFY(w.session()->isConnected());
        QVERIFY(rig);
        QTRY_VERIFY(!w.session()->isTaring());

        const char* fields[] = {"a", "b", "f"};
        auto* start = child<QPushButton>(&w, "startFlappingButton");
        auto* stop = child<QPushButton>(&w, "stopFlappingButton");
        auto* speed = child<QComboBox>(&w, "simSpeed");
        const RigLimits limits = rig->limits();
        int refused = 0, accepted = 0;
        std::mt19937_64 rng(20261213);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int step = 0; step < 200; ++step) {
            const double r = u(rng);
            if (r < 0.45) {
                // A field to anywhere in its range, most often near the coupled limits.
                const char* name = fields[rng() % 3];
                auto* spin = child<QDoubleSpinBox>(&w, qPrintable(QStringLiteral("%1Spin").arg(name)));
                auto* slider = child<QSlider>(&w, qPrintable(QStringLiteral("%1Slider").arg(name)));
                const double v = spin->minimum() + (spin->maximum() - spin->minimum()) * u(rng);
                if (u(rng) < 0.5)
                    spin->setValue(v);
                else
                    slider->setValue(static_cast<int>(slider->minimum() + (slider->maximum() - slider->minimum()) * u(rng)));
                if (std::string(name) == "a" && u(rng) < 0.5) {  // right at the coupled limit
                    const TailWaveform now = w.tailPanel()->waveform();
                    spin->setValue(limits.maxAmplitude(now.b_deg, now.f_hz) + (u(rng) < 0.5 ? 0.0 : 0.1));
                }
            } else if (r < 0.75) {
                const bool before = w.session()->isFlapping();
                const TailWaveform asked = w.tailPanel()->waveform();
                if (u(rng) < 0.5)
                    QTest::mouseClick(start, Qt::LeftButton);
                else
                    QTest::keyClick(&w, Qt::Key_F5);
                if (limits.allows(asked)) {
                    ++accepted;
                } else {
                    ++refused;
                    QCOMPARE(w.session()->isFlapping(), before);  // a refusal leaves the tail as it was
                }
            } else if (r < 0.85) {
                if (u(rng) < 0.5)
                    QTest::mouseClick(stop, Qt::LeftButton);
                else
                    QTest::keyClick(&w, Qt::Key_Escape);
                QVERIFY(!w.session()->isFlapping());
            } else if (r < 0.9) {
                w.session()->tare(0.2);
            } else if (r < 0.95) {
                speed->setCurrentIndex(static_cast<int>(rng() % speed->count()));
            } else {
                QTest::qWait(20);  // let samples flow under the current command
            }
            QCoreApplication::processEvents();
        }
        QTRY_VERIFY(!w.session()->isTaring());
        // The sequence explored both sides of the limits, and commands reached the rig.
        QVERIFY2(refused >= 10 && accepted >= 10, qPrintable(QStringLiteral("refused %1, accepted %2").arg(refused).arg(accepted)));
        QVERIFY(rig->checker().commands() >= 10);
        QVERIFY2(rig->checker().violations().isEmpty(), qPrintable(rig->checker().violations().join('\n')));
        // What the tail was commanded, sample by sample, stayed inside the angle limit.
        const PlotHistory& h = w.session()->history();
        const auto& theta = h.values(h.column("theta_deg"));
        QVERIFY(theta.size() > 100);
        for (double t : theta)
            QVERIFY2(std::abs(t) <= limits.amplitude_sum_max_deg + 1e-9, qPrintable(QString::number(t)));
        w.stopTail();
        w.session()->disconnectRig();
    }
};

QTEST_MAIN(TestGuiLimits)
#include "tst_gui_limits.moc"
