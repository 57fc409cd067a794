#include "wizards/sweep_preview_page.h"

#include <QCoreApplication>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>
#include <cmath>
#include <map>

#include "experiments/test_design.h"
#include "plot/scatter_view.h"
#include "wizards/sweep_wizard.h"

namespace finlab::ui {

QString formatTankTime(double seconds)
{
    if (seconds < 60.0)
        return QCoreApplication::translate("finlab::ui::SweepPreviewPage", "%1 s").arg(seconds, 0, 'f', 1);
    const long s = std::lround(seconds);
    return QStringLiteral("%1:%2:%3").arg(s / 3600).arg((s / 60) % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0'));
}

SweepPreviewPage::SweepPreviewPage(SweepWizard* wizard) : QWizardPage(wizard), wizard_(wizard)
{
    setTitle(tr("Preview"));
    setSubTitle(tr("The tests the plan asks for, over the a–f plane for each offset b."));
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    QFont f = summary_->font();
    f.setPointSizeF(f.pointSizeF() * 1.15);
    summary_->setFont(f);
    tabs_ = new QTabWidget;
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(tabs_, 1);
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Run"));
}

void SweepPreviewPage::initializePage()
{
    const SweepWizardState& state = wizard_->state();
    const SweepPlan& plan = state.plan;
    const std::unique_ptr<TestDesign> design = makeDesign(plan);
    const DesignOutlook outlook = design->outlook(state.done);
    planned_ = state.done.size() + outlook.known.size() + outlook.unknown_upper;
    estimated_s_ = estimatedTimeLeftS(plan, outlook);
    const bool adaptive = plan.strategy == SweepPlan::Strategy::Adaptive;
    QString text = adaptive ? tr("<b>%1</b> (adaptive): at most <b>%2</b> tests, %3 known now and up to %4 chosen from the results.")
                                  .arg(plan.name).arg(planned_).arg(outlook.known.size()).arg(outlook.unknown_upper)
                            : tr("<b>%1</b> (grid): <b>%2</b> tests.").arg(plan.name).arg(planned_);
    if (!state.done.empty())
        text += QLatin1Char(' ') + tr("%1 already done in the session.").arg(state.done.size());
    text += QLatin1Char(' ')
            + tr("Estimated tank time: <b>%1</b> (%2 measured cycles, at least %3 settling cycles or %4 s per test).")
                  .arg(formatTankTime(estimated_s_))
                  .arg(plan.cycles_per_test)
                  .arg(plan.settling_cycles)
                  .arg(plan.min_settling_s);
    text += QLatin1String("<br>") + tr("Session folder: %1").arg(state.dir.toHtmlEscaped());
    summary_->setText(text);

    // One tab per offset: planned (known) tests and the ones the session already holds.
    std::map<double, QList<QPointF>> planned, done;
    for (const TailWaveform& w : outlook.known)
        planned[w.b_deg].append(QPointF(w.f_hz, w.a_deg));
    for (const TestResult& r : state.done)
        done[r.waveform.b_deg].append(QPointF(r.waveform.f_hz, r.waveform.a_deg));
    std::map<double, int> offsets;
    for (const auto& [b, pts] : planned)
        offsets[b] += static_cast<int>(pts.size());
    for (const auto& [b, pts] : done)
        offsets[b] += 0;
    while (tabs_->count() > 0) {
        QWidget* w = tabs_->widget(0);
        tabs_->removeTab(0);
        delete w;
    }
    for (const auto& [b, count] : offsets) {
        auto* chart = new ScatterView;
        chart->setTitle(tr("b = %1 deg").arg(b));
        chart->setAxisTitles(tr("f (Hz)"), tr("a (deg)"));
        chart->setRanges(plan.f.from - plan.f.step, plan.f.to + plan.f.step, plan.a.from - plan.a.step, plan.a.to + plan.a.step);
        chart->setGroups({tr("planned (%1)").arg(planned[b].size()), tr("done (%1)").arg(done[b].size())},
                         {planned[b], done[b]});
        tabs_->addTab(chart, tr("b = %1°").arg(b));
    }
    if (adaptive && outlook.unknown_upper > 0)
        tabs_->setToolTip(tr("The adaptive design chooses its later tests from the results; only the known ones are drawn."));
}

}  // namespace finlab::ui
