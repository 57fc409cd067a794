#include "tuning/tuning_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHash>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>
#include <cmath>

#include "control/controller_spec.h"
#include "control/tuning.h"
#include "plot/plot_view.h"
#include "session/rig_session.h"
#include "tuning/rig_run_box.h"
#include "tuning/run_comparison.h"

namespace finlab::ui {

namespace {
const QStringList kFigureKeys{"pm", "gm", "ms", "wc", "ku", "pu", "overshoot", "rise", "settling", "hs_rmse"};
const QStringList kPaperPresets{"paper-p100", "paper-p109", "paper-p120", "paper-pi", "paper-ff-p", "paper-ff-pi"};
// IMC on the delay-free model with the Smith predictor ticked: `finlab tune --smith`.
const QString kSmithRule = QStringLiteral("smith-imc");
const QString kManual = QStringLiteral("manual");

// As `finlab tune` prints its figures.
QString num(double v, int precision = 4)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("inf");
}

QDoubleSpinBox* gainBox(QWidget* parent, const QString& name)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(0.0, 1e6);
    box->setDecimals(4);
    box->setKeyboardTracking(false);
    return box;
}
}  // namespace

TuningPanel::TuningPanel(RigSession* session, QWidget* parent)
    : QWidget(parent), session_(session),
      step_history_(QStringList{"t_s", "reference", "output", "command"}),
      half_sine_history_(QStringList{"t_s", "reference", "output", "command"})
{
    setObjectName("tuningPanel");
    buildControls();
    retranslate();
    updateAnalysis();
}

void TuningPanel::buildControls()
{
    model_group_ = new QGroupBox(this);
    model_label_ = new QLabel(model_group_);
    model_label_->setObjectName("tuningModel");
    model_label_->setWordWrap(true);
    load_model_ = new QPushButton(model_group_);
    load_model_->setObjectName("loadFopdt");
    auto* model_layout = new QVBoxLayout(model_group_);
    model_layout->addWidget(model_label_);
    model_layout->addWidget(load_model_);

    controller_group_ = new QGroupBox(this);
    type_label_ = new QLabel(controller_group_);
    rule_label_ = new QLabel(controller_group_);
    type_box_ = new QComboBox(controller_group_);
    type_box_->setObjectName("controllerType");
    // Each item holds the command line's name as its data and shows a title (retranslate).
    for (const char* type : {"p", "pi", "pid"})
        type_box_->addItem(QString(), QString::fromLatin1(type));
    type_box_->setCurrentIndex(1);
    rule_box_ = new QComboBox(controller_group_);
    rule_box_->setObjectName("tuningRule");
    for (const QString& rule : tuningRuleNames())
        rule_box_->addItem(QString(), rule);
    rule_box_->addItem(QString(), kSmithRule);
    rule_box_->insertSeparator(rule_box_->count());
    for (const QString& preset : kPaperPresets)
        rule_box_->addItem(QString(), preset);
    rule_box_->insertSeparator(rule_box_->count());
    rule_box_->addItem(QString(), kManual);
    feedforward_ = new QCheckBox(controller_group_);
    feedforward_->setObjectName("feedforward");
    smith_ = new QCheckBox(controller_group_);
    smith_->setObjectName("smith");
    load_static_ = new QPushButton(controller_group_);
    load_static_->setObjectName("loadStatic");
    static_label_ = new QLabel(controller_group_);
    static_label_->setWordWrap(true);
    kp_ = gainBox(controller_group_, "kp");
    ki_ = gainBox(controller_group_, "ki");
    kd_ = gainBox(controller_group_, "kd");
    tf_ = gainBox(controller_group_, "tf");
    auto* form = new QFormLayout(controller_group_);
    form->addRow(type_label_, type_box_);
    form->addRow(rule_label_, rule_box_);
    QDoubleSpinBox* boxes[4] = {kp_, ki_, kd_, tf_};
    for (int i = 0; i < 4; ++i) {
        gain_labels_[i] = new QLabel(controller_group_);
        form->addRow(gain_labels_[i], boxes[i]);
    }
    form->addRow(smith_);
    form->addRow(feedforward_);
    form->addRow(load_static_);
    form->addRow(static_label_);

    figures_group_ = new QGroupBox(this);
    auto* grid = new QGridLayout(figures_group_);
    for (int i = 0; i < 10; ++i) {
        figure_names_[i] = new QLabel(figures_group_);
        figure_values_[i] = new QLabel(figures_group_);
        figure_values_[i]->setObjectName("figure_" + kFigureKeys[i]);
        figure_values_[i]->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        figure_values_[i]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        grid->addWidget(figure_names_[i], i, 0);
        grid->addWidget(figure_values_[i], i, 1);
    }
    status_ = new QLabel(figures_group_);
    status_->setObjectName("tuningStatus");
    status_->setWordWrap(true);
    grid->addWidget(status_, 10, 0, 1, 2);

    run_box_ = new RigRunBox(session_, [this](const RigLimits& limits, RigRunController* out, QString* e) {
        return currentController(limits, out, e);
    }, this);

    auto* left = new QWidget(this);
    auto* left_layout = new QVBoxLayout(left);
    for (QGroupBox* g : {model_group_, controller_group_, figures_group_, static_cast<QGroupBox*>(run_box_)})
        left_layout->addWidget(g);
    left_layout->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(left);
    scroll->setWidgetResizable(true);
    scroll->setMinimumWidth(360);
    scroll->setMaximumWidth(440);

    step_plot_ = new PlotView(this);
    step_plot_->setObjectName("simulatedStep");
    half_sine_plot_ = new PlotView(this);
    half_sine_plot_->setObjectName("simulatedHalfSine");
    for (PlotView* p : {step_plot_, half_sine_plot_})
        p->setWindowSeconds(0.0);
    comparison_ = new RunComparison(this);
    auto* sims = new QSplitter(Qt::Horizontal, this);
    sims->addWidget(step_plot_);
    sims->addWidget(half_sine_plot_);
    auto* right = new QSplitter(Qt::Vertical, this);
    right->addWidget(sims);
    right->addWidget(comparison_);
    right->setStretchFactor(0, 2);
    right->setStretchFactor(1, 3);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(scroll);
    layout->addWidget(right, 1);

    connect(load_model_, &QPushButton::clicked, this, [this] { chooseModelFile(); });
    connect(load_static_, &QPushButton::clicked, this, [this] { chooseStaticFile(); });
    connect(type_box_, &QComboBox::currentIndexChanged, this, [this] { applyRule(); });
    connect(rule_box_, &QComboBox::currentIndexChanged, this, [this] { applyRule(); });
    connect(feedforward_, &QCheckBox::toggled, this, [this] { updateAnalysis(); });
    connect(smith_, &QCheckBox::toggled, this, [this](bool on) {
        // Without the predictor, smith-imc's gains are no longer what the rule means: they stay,
        // as gains set by hand.
        if (!on && rule() == kSmithRule) {
            const QSignalBlocker quiet(rule_box_);
            rule_box_->setCurrentIndex(rule_box_->findData(kManual));
        }
        updateAnalysis();
    });
    for (QDoubleSpinBox* box : boxes)
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { gainsEdited(); });
    connect(run_box_, &RigRunBox::runRecorded, comparison_, &RunComparison::addRun);
    connect(run_box_, &RigRunBox::runFinished, this, &TuningPanel::runFinished);
}

void TuningPanel::setModel(const FopdtModel& model)
{
    plant_ = FopdtPlant{model.K, model.tau_s, model.L_s, model.fit_percent};
    has_model_ = true;
    // The step record's columns, input to output.
    model_source_ = model.output.isEmpty() ? QString() : tr("from %1 to %2").arg(model.input, model.output);
    model_label_->setText(tr("K %1 N/deg, τ %2 s, L %3 s").arg(num(plant_.K), num(plant_.tau_s), num(plant_.L_s))
                          + (model_source_.isEmpty() ? QString() : QStringLiteral("\n") + model_source_));
    applyRule();
}

bool TuningPanel::loadModel(const QString& path, QString* error)
{
    FopdtPlant p;
    if (!FopdtPlant::readJson(path, &p, error))
        return false;
    FopdtModel m;
    m.K = p.K;
    m.tau_s = p.tau_s;
    m.L_s = p.L_s;
    m.fit_percent = p.fit_percent;
    setModel(m);
    model_source_ = QFileInfo(path).fileName();
    model_label_->setText(model_label_->text() + QStringLiteral("\n") + model_source_);
    return true;
}

bool TuningPanel::loadStaticModel(const QString& path, QString* error)
{
    const RigLimits limits = session_->isConnected() ? session_->limits() : RigLimits{};
    auto ff = StaticModelFeedforward::load(path, limits, error);
    if (!ff)
        return false;
    static_ff_ = ff;
    static_source_ = path;
    static_label_->setText(QFileInfo(path).fileName() + QStringLiteral(": ") + ff->description());
    return true;
}

bool TuningPanel::setRule(const QString& name)
{
    const int i = name.isEmpty() ? -1 : rule_box_->findData(name);
    if (i < 0)
        return false;
    rule_box_->setCurrentIndex(i);
    applyRule();
    return true;
}

QString TuningPanel::rule() const { return rule_box_->currentData().toString(); }

void TuningPanel::setControllerType(const QString& type)
{
    if (const int i = type_box_->findData(type); i >= 0)
        type_box_->setCurrentIndex(i);
}

QString TuningPanel::controllerType() const { return type_box_->currentData().toString(); }

void TuningPanel::setFeedforward(bool on) { feedforward_->setChecked(on); }

void TuningPanel::setSmithPredictor(bool on) { smith_->setChecked(on); }

bool TuningPanel::smithPredictor() const { return smith_->isChecked(); }

void TuningPanel::setGains(const PidGains& g)
{
    rule_box_->blockSignals(true);
    rule_box_->setCurrentIndex(rule_box_->findData(kManual));
    rule_box_->blockSignals(false);
    gains_ = g;
    Tf_s_ = 0.0;
    showGains();
    updateAnalysis();
}

void TuningPanel::applyRule()
{
    const QString name = rule();
    if (name == kManual) {
        gainsEdited();
        return;
    }
    status_->clear();
    if (kPaperPresets.contains(name)) {
        ControllerSpec spec;
        QString e;
        parseControllerSpec(name, &spec, &e);
        type_box_->blockSignals(true);
        type_box_->setCurrentIndex(type_box_->findData(controllerTypeName(spec.type)));
        type_box_->blockSignals(false);
        feedforward_->blockSignals(true);
        feedforward_->setChecked(spec.feedforward);
        feedforward_->blockSignals(false);
        {
            const QSignalBlocker quiet(smith_);  // the paper's controllers have no predictor
            smith_->setChecked(false);
        }
        gains_ = *spec.preset;
        Tf_s_ = 0.0;
    } else if (name == kSmithRule) {
        if (!has_model_) {
            updateAnalysis();
            return;
        }
        ControllerType type;
        parseControllerType(controllerType(), &type);
        {
            const QSignalBlocker quiet(smith_);
            smith_->setChecked(true);
        }
        const PidGains smith = smithGains(plant_, type, -1.0);  // λ = L, as finlab track's smith-* controllers
        if (const QString bad = tunedGainsProblem(kSmithRule, plant_, smith); !bad.isEmpty()) {
            clearAnalysis(bad);
            return;
        }
        gains_ = smith;
        Tf_s_ = 0.0;
    } else if (has_model_) {
        TuningRule rule;
        ControllerType type;
        parseTuningRule(name, &rule);
        parseControllerType(controllerType(), &type);
        TuningResult r;
        QString e;
        if (!tune(plant_, rule, type, {}, &r, &e)) {
            clearAnalysis(e);
            return;
        }
        gains_ = r.gains;
        Tf_s_ = r.Tf_s;
    }
    showGains();
    updateAnalysis();
}

void TuningPanel::showGains()
{
    QDoubleSpinBox* boxes[4] = {kp_, ki_, kd_, tf_};
    const double values[4] = {gains_.Kp, gains_.Ki, gains_.Kd, Tf_s_};
    for (int i = 0; i < 4; ++i) {
        boxes[i]->blockSignals(true);
        boxes[i]->setValue(values[i]);
        boxes[i]->blockSignals(false);
    }
}

void TuningPanel::gainsEdited()
{
    // A hand edit leaves the rule: the gains are the spin boxes' from here.
    if (rule() != kManual) {
        rule_box_->blockSignals(true);
        rule_box_->setCurrentIndex(rule_box_->findData(kManual));
        rule_box_->blockSignals(false);
    }
    gains_ = {kp_->value(), ki_->value(), kd_->value()};
    Tf_s_ = tf_->value();
    updateAnalysis();
}

void TuningPanel::clearAnalysis(const QString& why)
{
    // Nothing of the last gains stays on show: figures, responses and titles go with them.
    status_->setText(why);
    analysis_valid_ = false;
    for (QLabel* l : figure_values_)
        l->clear();
    step_history_.clear();
    half_sine_history_.clear();
    showResponses(tr("Simulated step"), tr("Simulated half-sine"));
}

void TuningPanel::showResponses(const QString& step_title, const QString& half_sine_title)
{
    step_plot_->setSource(&step_history_, "t_s", {{"reference", tr("reference")}, {"output", tr("force on the model")}});
    half_sine_plot_->setSource(&half_sine_history_, "t_s", {{"reference", tr("reference")}, {"output", tr("force on the model")}});
    step_plot_->setTitle(step_title);
    half_sine_plot_->setTitle(half_sine_title);
    for (PlotView* p : {step_plot_, half_sine_plot_}) {
        p->setAxisTitles(tr("t (s)"), tr("force (N)"));
        p->invalidate();
        p->refresh();
    }
}

void TuningPanel::updateAnalysis()
{
    if (!has_model_) {
        clearAnalysis(tr("Load a FOPDT model (a fit-step JSON, or Tune this model… in the model view)"));
        return;
    }
    if (const QString why = gains_.check(); !why.isEmpty()) {
        clearAnalysis(why);
        return;
    }
    const bool smith = smith_->isChecked();
    figures_ = analyseLoop(plant_, gains_, Tf_s_, 20000, smith ? std::optional<FopdtPlant>(plant_) : std::nullopt);
    ultimate_ = ultimatePoint(plant_);
    PidSettings settings;
    settings.gains = gains_;
    settings.Tf_s = Tf_s_;
    responses_ = simulateTuningResponses(plant_, settings, 60.0, 20.0, feedforward_->isChecked(), smith);
    analysis_valid_ = true;
    const TuningResponses& r = responses_;
    const QString values[10] = {num(figures_.phase_margin_deg) + QStringLiteral(" °"),
                                num(figures_.gain_margin),
                                num(figures_.Ms),
                                num(figures_.crossover_rad_s) + tr(" rad/s"),
                                num(ultimate_.Ku) + tr(" deg/N"),
                                num(ultimate_.Pu_s) + tr(" s"),
                                num(r.step_metrics.overshoot_percent, 3) + QStringLiteral(" %"),
                                num(r.step_metrics.rise_time_s, 3) + tr(" s"),
                                num(r.step_metrics.settling_time_s, 3) + tr(" s"),
                                num(r.half_sine_metrics.rmse, 3) + tr(" N")};
    for (int i = 0; i < 10; ++i)
        figure_values_[i]->setText(values[i]);
    if (!figures_.stable)
        status_->setText(tr("UNSTABLE: the loop has no positive phase margin or a gain margin below 1"));
    else if (status_->text() == tr("UNSTABLE: the loop has no positive phase margin or a gain margin below 1"))
        status_->clear();

    // Every 10 ms, as `finlab tune --responses` writes them.
    for (auto [history, response] : {std::pair{&step_history_, &r.step}, std::pair{&half_sine_history_, &r.half_sine}}) {
        history->clear();
        for (std::size_t i = 0; i < response->t_s.size(); i += 10)
            history->append({response->t_s[i], response->reference[i], response->output[i], response->command[i]});
    }
    showResponses(tr("Simulated step to %1 N").arg(num(r.step_to_N)),
                  tr("Simulated half-sine %1 → %2 N, period %3 s")
                      .arg(num(r.half_sine_min_N), num(r.half_sine_max_N), num(r.half_sine_period_s)));
}

QString TuningPanel::figureText(const QString& name) const
{
    const int i = kFigureKeys.indexOf(name);
    return i < 0 ? QString() : figure_values_[i]->text();
}

QString TuningPanel::statusText() const { return status_->text(); }

QString TuningPanel::controllerName() const
{
    return (smith_->isChecked() ? QStringLiteral("smith-") : QString())
           + (feedforward_->isChecked() ? QStringLiteral("ff-") : QString()) + controllerType();
}

bool TuningPanel::runOnRig(const QString& reference, double duration_s, double b_deg, double f_hz, QString* error)
{
    return run_box_->runOnRig(reference, duration_s, b_deg, f_hz, error);
}

bool TuningPanel::isRunning() const { return run_box_->isRunning(); }

bool TuningPanel::currentController(const RigLimits& limits, RigRunController* out, QString* error) const
{
    const QString why = gains_.check();
    if (!has_model_ || !why.isEmpty()) {
        *error = has_model_ ? why : tr("Load a FOPDT model first");
        return false;
    }
    RigRunController c;
    c.controller = controllerName();
    const QString rule_name = rule();
    // The run's name in the table and the legend: "PI AMIGO", "Smith-PI IMC", "Paper FF-PI".
    const QString controller_title = RunComparison::controllerTitle(c.controller);
    c.name = kPaperPresets.contains(rule_name)
                 ? tr("Paper %1").arg(RunComparison::controllerTitle(rule_name.mid(QStringLiteral("paper-").size())))
             : rule_name == kManual   ? tr("%1 by hand").arg(controller_title)
             : rule_name == kSmithRule ? QStringLiteral("%1 IMC").arg(controller_title)
                                       : QStringLiteral("%1 %2").arg(controller_title, rule_name.toUpper());
    // In the saved run's files, as `finlab track` words its own.
    c.gains_source = kPaperPresets.contains(rule_name)      ? QStringLiteral("paper")
                     : rule_name == kManual                  ? QStringLiteral("set by hand")
                     : rule_name == kSmithRule              ? QStringLiteral("imc on the delay-free FOPDT")
                                                            : rule_name + QStringLiteral(" on the FOPDT");
    c.gains = gains_;
    c.Tf_s = Tf_s_;
    c.plant = plant_;
    if (smith_->isChecked())
        c.smith = plant_;
    if (feedforward_->isChecked()) {
        if (static_source_.isEmpty()) {
            *error = tr("The feedforward needs a static model: load a finlab fit JSON");
            return false;
        }
        // Read against the connected rig's limits, so the inverse stays inside them.
        auto ff = StaticModelFeedforward::load(static_source_, limits, error);
        if (!ff)
            return false;
        c.feedforward = ff;
    }
    *out = c;
    return true;
}

void TuningPanel::chooseModelFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a FOPDT model"), QString(), tr("Model JSON (*.json)"));
    QString e;
    if (!path.isEmpty() && !loadModel(path, &e))
        status_->setText(e);
}

void TuningPanel::chooseStaticFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a static model"), QString(), tr("Model JSON (*.json)"));
    QString e;
    if (!path.isEmpty() && !loadStaticModel(path, &e))
        static_label_->setText(e);
}

void TuningPanel::changeEvent(QEvent* e)
{
    QWidget::changeEvent(e);
    if (e->type() == QEvent::LanguageChange) {
        retranslate();
        applyRule();  // the figures' units, the plots' titles and legends, a refusal's words
    }
}

QString TuningPanel::ruleTitle(const QString& rule)
{
    const QHash<QString, QString> titles{
        {"simc", tr("SIMC (Skogestad)")},
        {"imc", tr("IMC")},
        {"amigo", tr("AMIGO")},
        {"zn", tr("Ziegler–Nichols, step response")},
        {"zn-ultimate", tr("Ziegler–Nichols, ultimate cycle")},
        {"cc", tr("Cohen–Coon")},
        {"pm", tr("Phase margin")},
        {kSmithRule, tr("IMC with the Smith predictor")},
        {kManual, tr("By hand")},
    };
    if (const auto it = titles.find(rule); it != titles.end())
        return it.value();
    ControllerSpec spec;
    QString error;
    if (kPaperPresets.contains(rule) && parseControllerSpec(rule, &spec, &error) && spec.preset) {
        const QString type = (spec.feedforward ? QStringLiteral("FF-") : QString()) + controllerTypeName(spec.type).toUpper();
        return spec.type == ControllerType::P ? tr("The paper's %1, Kp %2").arg(type).arg(spec.preset->Kp)
                                              : tr("The paper's %1, Kp %2, Ki %3").arg(type).arg(spec.preset->Kp).arg(spec.preset->Ki);
    }
    return rule;
}

QString TuningPanel::ruleCommand(const QString& rule)
{
    if (rule == kManual)
        return tr("The gains as typed: finlab track --gains KP,KI,KD");
    if (rule == kSmithRule)
        return tr("On the command line: finlab tune --smith");
    if (kPaperPresets.contains(rule))
        return tr("On the command line: finlab track --controller %1").arg(rule);
    return tr("On the command line: finlab tune --rule %1").arg(rule);
}

void TuningPanel::retranslate()
{
    model_group_->setTitle(tr("Model K e^(−Ls) / (τs + 1)"));
    if (!has_model_)
        model_label_->setText(tr("No model"));
    load_model_->setText(tr("Load FOPDT model…"));
    controller_group_->setTitle(tr("Controller (parallel form, seconds)"));
    type_label_->setText(tr("Type"));
    rule_label_->setText(tr("Tuning"));
    const QString gain_names[4] = {tr("Kp (deg/N)"), tr("Ki (deg/(N s))"), tr("Kd (deg s/N)"), tr("Tf (s)")};
    for (int i = 0; i < 4; ++i) gain_labels_[i]->setText(gain_names[i]);
    feedforward_->setText(tr("Feedforward (static model inverse)"));
    smith_->setText(tr("Dead-time compensation (Smith predictor)"));
    load_static_->setText(tr("Load static model…"));
    if (!static_ff_)
        static_label_->setText(tr("On the rig the feedforward inverts a finlab fit model; on the simulated model it is r / K."));
    figures_group_->setTitle(tr("Loop on the model"));
    const QString names[10] = {tr("Phase margin"), tr("Gain margin"), tr("Ms"), tr("Crossover"), tr("Ultimate gain"),
                               tr("Ultimate period"), tr("Step overshoot"), tr("Step rise (10–90 %)"),
                               tr("Step settling (2 %)"), tr("Half-sine RMSE")};
    for (int i = 0; i < 10; ++i) figure_names_[i]->setText(names[i]);
    load_model_->setToolTip(tr("Read a FOPDT model: the JSON of finlab fit-step or of the model view"));
    for (int i = 0; i < type_box_->count(); ++i) {
        const QString type = type_box_->itemData(i).toString();
        type_box_->setItemText(i, type.toUpper());
        type_box_->setItemData(i, tr("On the command line: finlab track --controller %1").arg(type), Qt::ToolTipRole);
    }
    for (int i = 0; i < rule_box_->count(); ++i) {
        const QString rule = rule_box_->itemData(i).toString();
        if (rule.isEmpty())
            continue;  // a separator
        rule_box_->setItemText(i, ruleTitle(rule));
        rule_box_->setItemData(i, ruleCommand(rule), Qt::ToolTipRole);
    }
    type_box_->setToolTip(tr("P, PI or PID, parallel form: u = Kp e + Ki ∫e dt + Kd de/dt"));
    rule_box_->setToolTip(tr("The tuning rules of finlab tune, IMC on the delay-free model with the Smith predictor, "
                             "the paper's gains, or by hand (edit the gains)"));
    feedforward_->setToolTip(tr("Add the static model's inverse to the command (the ff- controllers of finlab track)"));
    smith_->setToolTip(tr("Feed the controller the force the model predicts once its dead time has passed (the smith- "
                          "controllers of finlab track); the margins are those of the loop with the predictor"));
    load_static_->setToolTip(tr("Read a static model (finlab fit JSON) for the feedforward on the rig"));
    kp_->setToolTip(tr("Proportional gain, deg of amplitude per N of error"));
    ki_->setToolTip(tr("Integral gain, deg per N·s"));
    kd_->setToolTip(tr("Derivative gain, deg·s per N"));
    tf_->setToolTip(tr("Derivative filter time constant (0: Td / 10)"));
    step_plot_->setToolTip(tr("Closed-loop step response simulated on the model, delay exact"));
    half_sine_plot_->setToolTip(tr("Closed-loop response to the half-sine reference simulated on the model"));
}

}  // namespace finlab::ui
