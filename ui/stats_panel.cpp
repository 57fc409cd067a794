#include "stats_panel.h"

#include <QEvent>
#include <QFont>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "plot/plot_view.h"

namespace finlab::ui {

StatsPanel::StatsPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName("statsPanel");
    title_ = new QLabel(this);
    delta_ = new QLabel(this);
    delta_->setObjectName("cursorDelta");
    // Wrapped, so that a longer readout (cursors set, another language) never widens the window.
    title_->setWordWrap(true);
    delta_->setWordWrap(true);
    table_ = new QTableWidget(0, 8, this);
    table_->setObjectName("statsTable");
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    QFont small = table_->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    table_->setFont(small);
    table_->horizontalHeader()->setFont(small);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addWidget(table_, 1);
    layout->addWidget(delta_);
    retranslate();
}

namespace {
QString number(double v) { return std::isnan(v) ? QStringLiteral("–") : QString::number(v, 'f', 4); }
}  // namespace

void StatsPanel::show(ChartView* view)
{
    view_ = view;
    auto* plot = qobject_cast<PlotView*>(view);
    title_->setText(view ? view->title() : QString());
    if (!plot) {
        table_->setRowCount(0);
        delta_->setText(tr("The polar view has no cursors; pick a time plot for statistics"));
        return;
    }
    const QList<SeriesReadout> rows = plot->readout();
    table_->setRowCount(rows.size());
    for (int r = 0; r < rows.size(); ++r) {
        const SeriesReadout& s = rows[r];
        const double delta = s.at_cursor[1] - s.at_cursor[0];
        const QStringList cells{s.label, number(s.stats.mean()), number(s.stats.count() > 1 ? s.stats.sd() : NAN),
                                number(s.stats.min()), number(s.stats.max()), number(s.at_cursor[0]),
                                number(s.at_cursor[1]),   number(delta)};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = table_->item(r, c);
            if (!item) {
                table_->setItem(r, c, item = new QTableWidgetItem);
                if (c > 0)  // the figures line up by their digits
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            }
            item->setText(cells[c]);
        }
    }
    const auto c1 = plot->cursor(0), c2 = plot->cursor(1);
    if (c1 && c2)
        delta_->setText(tr("Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s").arg(*c1, 0, 'f', 3).arg(*c2, 0, 'f', 3).arg(*c2 - *c1, 0, 'f', 3));
    else
        delta_->setText(tr("Click a plot for cursor 1, shift+click for cursor 2"));
}

QString StatsPanel::deltaText() const { return delta_->text(); }

void StatsPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(e);
}

void StatsPanel::retranslate()
{
    table_->setHorizontalHeaderLabels({tr("Series"), tr("Mean"), tr("SD"), tr("Min"), tr("Max"), tr("Cursor 1"), tr("Cursor 2"),
                                    tr("Δ 2−1")});
    table_->setToolTip(tr("Statistics of the data visible in the active plot, and the values at the cursors"));
    delta_->setToolTip(tr("Time between the two cursors"));
    title_->setToolTip(tr("The active plot"));
    show(view_);
}

}  // namespace finlab::ui
