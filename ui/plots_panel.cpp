#include "plots_panel.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>

namespace finlab::ui {

namespace {
const double kWindows[] = {5, 10, 30, 60, 300, 1800, 0};

// A one-line label that never widens its row: cut with "…" when the row is short, whole in its
// tooltip. QLabel has no eliding of its own.
class ElidingLabel final : public QLabel {
public:
    using QLabel::QLabel;
    QSize minimumSizeHint() const override { return {fontMetrics().averageCharWidth() * 4, QLabel::minimumSizeHint().height()}; }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter painter(this);
        painter.setPen(palette().color(QPalette::Disabled, QPalette::WindowText));
        painter.drawText(contentsRect(), static_cast<int>(alignment()), fontMetrics().elidedText(text(), Qt::ElideRight, contentsRect().width()));
    }
};
}  // namespace

PlotsPanel::PlotsPanel(const PlotHistory* history, PolarView* polar, QWidget* parent) : QWidget(parent), polar_(polar)
{
    setObjectName("plotsPanel");
    auto* top = new QHBoxLayout;
    window_label_ = new QLabel(this);
    window_box_ = new QComboBox(this);
    window_box_->setObjectName("windowBox");
    for (double w : kWindows)
        window_box_->addItem(QString(), w);
    window_box_->setCurrentIndex(1);
    pause_ = new QPushButton(this);
    pause_->setObjectName("pauseButton");
    pause_->setCheckable(true);
    reset_ = new QPushButton(this);
    reset_->setObjectName("resetViewButton");
    export_image_ = new QPushButton(this);
    export_image_->setObjectName("exportImageButton");
    export_data_ = new QPushButton(this);
    export_data_->setObjectName("exportDataButton");
    hint_ = new ElidingLabel(this);
    hint_->setObjectName("plotHint");
    hint_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    top->addWidget(window_label_);
    top->addWidget(window_box_);
    top->addWidget(pause_);
    top->addWidget(reset_);
    top->addSpacing(12);
    top->addWidget(export_image_);
    top->addWidget(export_data_);
    top->addWidget(hint_, 1);  // takes what the buttons leave

    auto* grid = new QGridLayout;
    grid->setSpacing(4);
    const QString t = QStringLiteral("t_s");
    for (int i = 0; i < 4; ++i) {
        auto* view = new PlotView(this);
        view->setObjectName(QStringLiteral("plot%1").arg(i));
        view->setGapSeconds(kSampleGapS);  // no line across a tare or an outage
        plots_.append(view);
        grid->addWidget(view, i / 2, i % 2);
        connect(view, &ChartView::activated, this, &PlotsPanel::setActiveView);
    }
    plots_[0]->setSource(history, t, {{"fx_N", "Fx"}, {"fy_N", "Fy"}, {"fz_N", "Fz"}});
    plots_[1]->setSource(history, t, {{"mx_Nm", "Mx"}, {"my_Nm", "My"}, {"mz_Nm", "Mz"}});
    plots_[2]->setSource(history, t, {{"forward_N", "forward"}, {"lateral_N", "lateral"},
                                      {"forward_cycle_N", "forward (cycle)"},
                                      {"lateral_cycle_N", "lateral (cycle)"}});
    plots_[3]->setSource(history, t, {{"theta_deg", "θ"}});
    polar_->setSource(history, t, "forward_cycle_N", "lateral_cycle_N");
    connect(polar_, &ChartView::activated, this, &PlotsPanel::setActiveView);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addLayout(grid, 1);

    connect(window_box_, &QComboBox::currentIndexChanged, this,
            [this] { setWindowSeconds(window_box_->currentData().toDouble()); });
    connect(pause_, &QPushButton::toggled, this, &PlotsPanel::setPaused);
    connect(reset_, &QPushButton::clicked, this, &PlotsPanel::resetViews);
    connect(export_image_, &QPushButton::clicked, this, &PlotsPanel::exportImageRequested);
    connect(export_data_, &QPushButton::clicked, this, &PlotsPanel::exportDataRequested);
    setActiveView(plots_[2]);
    retranslate();
}

QList<ChartView*> PlotsPanel::allViews() const
{
    QList<ChartView*> views;
    for (PlotView* p : plots_)
        views.append(p);
    views.append(polar_);
    return views;
}

void PlotsPanel::setActiveView(ChartView* view)
{
    if (view == active_)
        return;
    active_ = view;
    for (ChartView* v : allViews())
        v->setStyleSheet(v == active_ ? "QGraphicsView { border: 2px solid #3a7bd5; }" : "QGraphicsView { border: 2px solid transparent; }");
    emit activeViewChanged(view);
}

void PlotsPanel::setWindowSeconds(double seconds)
{
    const int index = window_box_->findData(seconds);
    if (index >= 0 && index != window_box_->currentIndex()) {
        window_box_->setCurrentIndex(index);  // comes back here through the signal
        return;
    }
    for (PlotView* p : plots_)
        p->setWindowSeconds(seconds);
    polar_->setWindowSeconds(seconds);
    polar_->refresh();
}

double PlotsPanel::windowSeconds() const { return window_box_->currentData().toDouble(); }

void PlotsPanel::setPaused(bool paused)
{
    if (pause_->isChecked() != paused) {
        pause_->setChecked(paused);
        return;
    }
    for (PlotView* p : plots_)
        p->setPaused(paused);
}

bool PlotsPanel::isPaused() const { return pause_->isChecked(); }

void PlotsPanel::resetViews()
{
    setPaused(false);
    for (PlotView* p : plots_)
        p->resetView();
}

void PlotsPanel::refresh()
{
    for (PlotView* p : plots_)
        if (p->isFollowing())
            p->refresh();
    if (!isPaused())
        polar_->refresh();
}

void PlotsPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(e);
}

void PlotsPanel::retranslate()
{
    window_label_->setText(tr("Time window:"));
    const QStringList names{tr("5 s"), tr("10 s"), tr("30 s"), tr("1 min"), tr("5 min"), tr("30 min"), tr("Whole history")};
    for (int i = 0; i < names.size(); ++i)
        window_box_->setItemText(i, names[i]);
    window_box_->setToolTip(tr("How much of the latest data the plots show"));
    pause_->setText(tr("Pause"));
    pause_->setToolTip(tr("Freeze the plots to read them; acquisition and recording go on (Space)"));
    reset_->setText(tr("Follow"));
    reset_->setToolTip(tr("Undo zoom and pan and follow the latest data again (Home)"));
    export_image_->setText(tr("Export image…"));
    export_image_->setToolTip(tr("Save the active plot as PNG, SVG or PDF at a chosen size"));
    export_data_->setText(tr("Export data…"));
    export_data_->setToolTip(tr("Save the data behind the active plot (visible range or all) as CSV"));
    hint_->setText(tr("wheel: zoom · drag: pan · click / shift+click: cursors"));
    hint_->setToolTip(hint_->text());
    const QString t = tr("t (s)");
    plots_[0]->setTitle(tr("Raw forces"));
    plots_[0]->setAxisTitles(t, tr("force (N)"));
    plots_[1]->setTitle(tr("Raw torques"));
    plots_[1]->setAxisTitles(t, tr("torque (N·m)"));
    plots_[2]->setTitle(tr("Forward and lateral force"));
    plots_[2]->setAxisTitles(t, tr("force (N)"));
    plots_[3]->setTitle(tr("Commanded tail angle"));
    plots_[3]->setAxisTitles(t, tr("θ (deg)"));
    plots_[2]->setSeriesLabels({tr("forward"), tr("lateral"), tr("forward (cycle)"), tr("lateral (cycle)")});
    plots_[3]->setSeriesLabels({tr("θ commanded")});
    polar_->setTitle(tr("Cycle-mean force (N), 0° = forward"));
    polar_->setLabels(tr("latest cycle"), tr("cycle means in the window"), QString());
    for (ChartView* v : allViews())
        v->setToolTip(tr("Click to make this the active plot (statistics, export)"));
}

}  // namespace finlab::ui
