#include "wizards/profile_result_page.h"

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "io/csv_table.h"
#include "plot/plot_view.h"
#include "wizards/profile_wizard.h"

namespace finlab::ui {

ProfileResultPage::ProfileResultPage(ProfileWizard* wizard) : QWizardPage(wizard), wizard_(wizard)
{
    setTitle(tr("Result"));
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    magnitude_ = new PlotView;
    angle_ = new PlotView;
    levels_ = new QTableWidget;
    levels_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    levels_->verticalHeader()->hide();
    levels_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(magnitude_);
    split->addWidget(angle_);
    split->addWidget(levels_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 3);
    split->setStretchFactor(2, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(split, 1);
    // The plots decimate to their width: redraw once they are laid out and whenever they resize
    // (a refresh that would draw the same is skipped).
    refresh_ = new QTimer(this);
    refresh_->setInterval(200);
    connect(refresh_, &QTimer::timeout, this, [this] {
        magnitude_->refresh();
        angle_->refresh();
    });
}

void ProfileResultPage::initializePage()
{
    const ProfileWizardState& state = wizard_->state();
    CsvTable table;
    QString error;
    if (!CsvTable::read(state.samples_path, &table, &error)) {
        summary_->setText(tr("Cannot read the samples: %1").arg(error));
        return;
    }
    // Times from the start of the run, so the steps sit at the times the parameters gave.
    const int t_col = table.column(QStringLiteral("t_s"));
    if (t_col >= 0 && table.rows() > 0) {
        const double t0 = table.data[t_col].front();
        for (double& t : table.data[t_col])
            t -= t0;
    }
    data_ = PlotHistory::fromTable(table);
    const bool step = wizard_->kind() == ProfileWizard::Kind::Step;
    magnitude_->setTitle(tr("Force magnitude |(forward, lateral)| of the cycle means"));
    magnitude_->setSource(&data_, QStringLiteral("t_s"), {{QStringLiteral("magnitude_cycle_N"), tr("magnitude (N)")}});
    magnitude_->setAxisTitles(tr("t from the start (s)"), tr("N"));
    angle_->setTitle(tr("Force angle atan2(lateral, forward) and the commanded tail"));
    angle_->setSource(&data_, QStringLiteral("t_s"),
                      {{QStringLiteral("angle_cycle_deg"), tr("angle (deg)")},
                       {QStringLiteral("a_deg"), tr("a (deg)")},
                       {QStringLiteral("b_deg"), tr("b (deg)")}});
    angle_->setAxisTitles(tr("t from the start (s)"), tr("deg"));
    for (PlotView* v : {magnitude_, angle_}) {
        v->setWindowSeconds(0.0);
        v->invalidate();
        v->refresh();
    }
    refresh_->start();
    QString text = tr("%1 samples in %2.").arg(state.rows).arg(state.samples_path.toHtmlEscaped());
    if (step) {
        text += QLatin1Char(' ') + tr("Fit the first-order-plus-dead-time model with: finlab fit-step --in %1 --input %2 "
                                          "--output magnitude_cycle_N --json model.json")
                                       .arg(state.samples_path.toHtmlEscaped(),
                                            state.step.kind == StepProfile::Kind::Offset ? QStringLiteral("b_deg")
                                                                                         : QStringLiteral("a_deg"));
        levels_->setColumnCount(6);
        levels_->setHorizontalHeaderLabels({tr("Step"), tr("At t (s)"), tr("Magnitude before (N)"), tr("Magnitude after (N)"),
                                            tr("Angle before (deg)"), tr("Angle after (deg)")});
        levels_->setRowCount(static_cast<int>(state.levels.size()));
        for (int k = 0; k < static_cast<int>(state.levels.size()); ++k) {
            const StepLevels& l = state.levels[k];
            const double values[] = {k + 1.0, state.step.stepTimeS(k), l.magnitude_before_N, l.magnitude_after_N,
                                     l.angle_before_deg, l.angle_after_deg};
            for (int c = 0; c < 6; ++c) {
                auto* item = new QTableWidgetItem(c < 2 ? QString::number(values[c]) : QString::number(values[c], 'f', 4));
                item->setData(Qt::UserRole, values[c]);
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);  // figures line up by their digits
                levels_->setItem(k, c, item);
            }
        }
    } else {
        text += QLatin1Char(' ') + tr("Cycle-averaged forward force against a: r = %1.").arg(state.forward_vs_a, 0, 'f', 3);
        if (state.modulation.kind == ModulationProfile::Kind::AmplitudeOffset)
            text += QLatin1Char(' ') + tr("Lateral force against b: r = %1.").arg(state.lateral_vs_b, 0, 'f', 3);
        text += QLatin1Char(' ') + tr("Fit the static models with: finlab fit --in %1/samples.csv")
                                       .arg(wizard_->state().dir.toHtmlEscaped());
        levels_->hide();
    }
    summary_->setText(text);
}

}  // namespace finlab::ui
