#include "models/step_model_page.h"

#include <QComboBox>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "identification/step_records.h"
#include "io/json_file.h"
#include "plot/plot_view.h"

namespace finlab::ui {

namespace {
// As `finlab fit-step` prints a figure and its standard error.
QString withError(double v, double se)
{
    return QString::number(v, 'g', 4) + QStringLiteral(" ± ")
           + (std::isfinite(se) ? QString::number(se, 'g', 2) : QStringLiteral("?"));
}
}  // namespace

StepModelPage::StepModelPage(QWidget* parent)
    : QWidget(parent), history_(QStringList{"t_s", "input", "output", "fitted"})
{
    setObjectName("stepModelPage");
    input_box_ = new QComboBox(this);
    input_box_->setObjectName("stepInput");
    input_box_->addItems({"a_deg", "b_deg"});
    input_label_ = new QLabel(this);
    k_name_ = new QLabel(this);
    tau_name_ = new QLabel(this);
    l_name_ = new QLabel(this);
    k_ = new QLabel(this);
    k_->setObjectName("fopdtK");
    tau_ = new QLabel(this);
    tau_->setObjectName("fopdtTau");
    l_ = new QLabel(this);
    l_->setObjectName("fopdtL");
    for (QLabel* l : {k_, tau_, l_}) {
        QFont f = l->font();
        f.setPointSizeF(f.pointSizeF() * 1.3);
        f.setBold(true);
        l->setFont(f);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    details_ = new QLabel(this);
    details_->setObjectName("fopdtDetails");
    details_->setWordWrap(true);
    fit_button_ = new QPushButton(this);
    fit_button_->setObjectName("fitStep");
    save_button_ = new QPushButton(this);
    save_button_->setObjectName("saveFopdt");
    tune_button_ = new QPushButton(this);
    tune_button_->setObjectName("tuneFopdt");
    save_button_->setEnabled(false);
    tune_button_->setEnabled(false);
    response_plot_ = new PlotView(this);
    response_plot_->setObjectName("fopdtResponsePlot");
    input_plot_ = new PlotView(this);
    input_plot_->setObjectName("fopdtInputPlot");
    for (PlotView* p : {response_plot_, input_plot_})
        p->setWindowSeconds(0.0);

    auto* grid = new QGridLayout;
    grid->addWidget(input_label_, 0, 0);
    grid->addWidget(input_box_, 0, 1);
    grid->addWidget(fit_button_, 0, 2);
    grid->addWidget(k_name_, 1, 0);
    grid->addWidget(k_, 1, 1, 1, 2);
    grid->addWidget(tau_name_, 2, 0);
    grid->addWidget(tau_, 2, 1, 1, 2);
    grid->addWidget(l_name_, 3, 0);
    grid->addWidget(l_, 3, 1, 1, 2);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(save_button_);
    buttons->addWidget(tune_button_);
    buttons->addStretch(1);
    auto* left = new QVBoxLayout;
    left->addLayout(grid);
    left->addWidget(details_);
    left->addLayout(buttons);
    left->addStretch(1);
    auto* left_widget = new QWidget(this);
    left_widget->setLayout(left);
    left_widget->setMaximumWidth(420);
    auto* plots = new QSplitter(Qt::Vertical, this);
    plots->addWidget(response_plot_);
    plots->addWidget(input_plot_);
    plots->setStretchFactor(0, 3);
    plots->setStretchFactor(1, 1);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(left_widget);
    layout->addWidget(plots, 1);

    connect(fit_button_, &QPushButton::clicked, this, [this] {
        QString e;
        fit(&e);
    });
    connect(save_button_, &QPushButton::clicked, this, [this] {
        QString path, e;
        details_->setText(saveModel(&path, &e) ? tr("Saved %1").arg(QDir::toNativeSeparators(path)) : e);
    });
    connect(tune_button_, &QPushButton::clicked, this, [this] {
        if (has_model_)
            emit tuneRequested(result_.model);
    });
    retranslate();
}

QString StepModelPage::outputColumn() const { return lateral_ ? "lateral_cycle_N" : "forward_cycle_N"; }

bool StepModelPage::setSession(const QString& dir, bool lateral, QString* error)
{
    dir_ = dir;
    lateral_ = lateral;
    has_model_ = false;
    save_button_->setEnabled(false);
    tune_button_->setEnabled(false);
    for (QLabel* l : {k_, tau_, l_}) l->clear();
    if (!QFileInfo::exists(QDir(dir).filePath("samples.csv"))) {
        *error = tr("%1: no samples.csv with a step test").arg(QDir::toNativeSeparators(dir));
        details_->setText(*error);
        return false;
    }
    return true;
}

bool StepModelPage::fit(QString* error)
{
    has_model_ = false;
    save_button_->setEnabled(false);
    tune_button_->setEnabled(false);
    for (QLabel* l : {k_, tau_, l_}) l->clear();
    const QString path = QDir(dir_).filePath("samples.csv");
    StepColumns columns{"t_s", input_box_->currentText(), {outputColumn()}};
    std::vector<StepRecord> records(1);
    if (!loadStepRecord(path, columns, &records[0], &skipped_, error) || !fitFopdt(records, {}, &result_, error)) {
        details_->setText(*error);
        return false;
    }
    result_.model.input = columns.input;
    result_.model.output = outputColumn();
    record_ = records[0];
    has_model_ = true;
    save_button_->setEnabled(true);
    tune_button_->setEnabled(true);
    showFit();
    return true;
}

void StepModelPage::showFit()
{
    const FopdtModel& m = result_.model;
    k_->setText(withError(m.K, m.K_se) + tr(" N/deg"));
    tau_->setText(withError(m.tau_s, m.tau_se) + tr(" s"));
    l_->setText(withError(m.L_s, m.L_se) + tr(" s"));
    QString text = tr("Steps: %1, rows: %8; fit %2 %. Two-point start: K %3, τ %4 s, L %5 s. Residuals: RMSE %6, "
                      "lag-1 autocorrelation %7.")
                       .arg(result_.steps)
                       .arg(QString::number(m.fit_percent, 'f', 1))
                       .arg(QString::number(result_.start.K, 'g', 4), QString::number(result_.start.tau_s, 'g', 3),
                            QString::number(result_.start.L_s, 'g', 3), QString::number(result_.rmse, 'g', 3),
                            QString::number(result_.residual_lag1, 'f', 2))
                       .arg(record_.t.size());
    if (result_.residual_lag1 > 0.5)
        text += QLatin1Char(' ') + tr("The residuals are correlated: the standard errors assume white residuals and are optimistic.");
    details_->setText(text);
    history_.clear();
    for (std::size_t i = 0; i < record_.t.size(); ++i)
        history_.append({record_.t[i], record_.u[i], record_.y[i], result_.fitted[0][i]});
    response_plot_->setSource(&history_, "t_s", {{"output", tr("measured %1").arg(m.output)}, {"fitted", tr("FOPDT")}});
    input_plot_->setSource(&history_, "t_s", {{"input", m.input}});
    response_plot_->setAxisTitles(tr("t (s)"), tr("force (N)"));
    input_plot_->setAxisTitles(tr("t (s)"), tr("input (deg)"));
    response_plot_->setTitle(tr("Step response and fitted FOPDT"));
    input_plot_->setTitle(tr("Stepped input"));
    for (PlotView* p : {response_plot_, input_plot_}) {
        p->invalidate();
        p->refresh();
    }
}

QString StepModelPage::savedPath() const
{
    return QDir(dir_).filePath(lateral_ ? QStringLiteral("fopdt_lateral.json") : QStringLiteral("fopdt_forward.json"));
}

bool StepModelPage::saveModel(QString* path, QString* error)
{
    if (!has_model_) {
        *error = tr("Fit the step response first");
        return false;
    }
    *path = savedPath();
    return saveJsonFile(*path, fopdtFitFileJson(result_, {record_.source}, record_.t.size(), skipped_), error);
}

void StepModelPage::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    QTimer::singleShot(0, this, [this] {
        for (PlotView* p : {response_plot_, input_plot_}) {
            p->invalidate();
            p->refresh();
        }
    });
}

void StepModelPage::changeEvent(QEvent* e)
{
    QWidget::changeEvent(e);
    if (e->type() == QEvent::LanguageChange)
        retranslate();
}

void StepModelPage::retranslate()
{
    input_label_->setText(tr("Stepped input"));
    k_name_->setText(tr("K"));
    tau_name_->setText(tr("τ"));
    l_name_->setText(tr("L"));
    fit_button_->setText(tr("Fit FOPDT"));
    save_button_->setText(tr("Save model"));
    save_button_->setToolTip(tr("Writes the model JSON (as finlab fit-step --json) into the session folder"));
    tune_button_->setText(tr("Tune this model…"));
    input_box_->setToolTip(tr("The stepped column: a_deg for amplitude steps, b_deg for offset steps"));
    fit_button_->setToolTip(tr("Fit K, τ and L to the steps, as finlab fit-step"));
    tune_button_->setToolTip(tr("Open the controller tuning panel on this model"));
    response_plot_->setToolTip(tr("The measured cycle-mean force and the fitted FOPDT's response"));
    input_plot_->setToolTip(tr("The stepped input"));
    if (has_model_)
        showFit();
}

}  // namespace finlab::ui
