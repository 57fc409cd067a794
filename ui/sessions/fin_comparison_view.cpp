#include "sessions/fin_comparison_view.h"

#include <QComboBox>
#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "plot/data_chart_view.h"

namespace finlab::ui {

namespace {
enum Column { kFin, kRig, kTests, kA, kB, kF, kForward, kPaper, kSwims, kNote, kColumns };
QString num(double v, int decimals) { return QString::number(v, 'f', decimals); }
}  // namespace

FinComparisonView::FinComparisonView(QWidget* parent) : QWidget(parent)
{
    setObjectName("finComparison");
    hint_ = new QLabel(this);
    hint_->setWordWrap(true);
    table_ = new QTableWidget(0, kColumns, this);
    table_->setObjectName("finTable");
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    chart_ = new DataChartView(this);
    chart_->setObjectName("finChart");
    chart_->setMinimumHeight(300);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(table_);
    split->addWidget(chart_);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(hint_);
    layout->addWidget(split, 1);
    connect(table_, &QTableWidget::cellChanged, this, &FinComparisonView::noteEdited);
    retranslate();
}

bool FinComparisonView::setSessions(const QStringList& dirs, QString* error)
{
    std::vector<FinComparisonRow> rows;
    if (!buildFinComparison(dirs, &rows, error))
        return false;
    rows_ = std::move(rows);
    fillTable();
    updateChart();
    return true;
}

bool FinComparisonView::setNote(int row, const FinNote& note, QString* error)
{
    if (row < 0 || std::size_t(row) >= rows_.size()) {
        *error = tr("no such row");
        return false;
    }
    if (!note.write(rows_[std::size_t(row)].dir, error))
        return false;
    rows_[std::size_t(row)].note = note;
    return true;
}

void FinComparisonView::noteEdited(int row, int column)
{
    if (filling_ || column != kNote)
        return;
    FinNote note = rows_[std::size_t(row)].note;
    note.note = table_->item(row, column)->text();
    QString error;
    if (setNote(row, note, &error))
        emit message(tr("Note saved in %1").arg(rows_[std::size_t(row)].dir));
    else
        QMessageBox::warning(this, tr("Fin note"), error);
}

void FinComparisonView::fillTable()
{
    filling_ = true;
    table_->clearContents();
    table_->setRowCount(int(rows_.size()));
    for (int row = 0; row < int(rows_.size()); ++row) {
        const FinComparisonRow& r = rows_[std::size_t(row)];
        const TailWaveform& w = r.best.waveform;
        const QStringList cells{r.fin_label,
                                r.rig,
                                r.complete ? QString::number(r.tests) : tr("%1 (interrupted)").arg(r.tests),
                                num(w.a_deg, 1),
                                num(w.b_deg, 1),
                                num(w.f_hz, 2),
                                num(r.best.forward_N, 4),
                                r.paper_force_N ? num(*r.paper_force_N, 4) : QStringLiteral("–"),
                                QString(),
                                r.note.note};
        for (int c = 0; c < kColumns; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c != kNote)
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            if (c == kFin)
                item->setToolTip(r.dir);
            if (c >= kTests && c <= kPaper)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, c, item);
        }
        auto* swims = new QComboBox(table_);
        swims->setObjectName(QStringLiteral("swims%1").arg(row));
        swims->addItems({tr("not tried"), tr("yes"), tr("no")});
        swims->setToolTip(tr("Does the robot swim with this fin? Saved in the session's folder"));
        swims->setCurrentIndex(!r.note.swims ? 0 : *r.note.swims ? 1 : 2);
        connect(swims, &QComboBox::currentIndexChanged, this, [this, row](int index) {
            FinNote note = rows_[std::size_t(row)].note;
            note.swims = index == 0 ? std::nullopt : std::optional<bool>(index == 1);
            QString error;
            if (setNote(row, note, &error))
                emit message(tr("Note saved in %1").arg(rows_[std::size_t(row)].dir));
            else
                QMessageBox::warning(this, tr("Fin note"), error);
        });
        table_->setCellWidget(row, kSwims, swims);
    }
    table_->resizeColumnsToContents();
    filling_ = false;
}

void FinComparisonView::updateChart()
{
    ChartData data;
    data.kind = ChartData::Kind::Bars;
    data.title = tr("Mean forward force at each fin's best regime");
    data.x_title = tr("fin (thickness in mm, size)");
    data.y_title = tr("force (N)");
    ChartSeries measured{tr("measured"), {}, {}, {}};
    ChartSeries paper{tr("paper"), {}, {}, {}};
    bool any_paper = false;
    for (const FinComparisonRow& r : rows_) {
        // The axis has a seventh of the width per fin: "1.016 large" rather than the full label.
        data.categories << QString(r.fin_label).remove(QStringLiteral("Polyester ")).remove(QStringLiteral(" mm")).remove(QLatin1Char(','));
        measured.y.push_back(r.best.forward_N);
        paper.y.push_back(r.paper_force_N.value_or(NAN));
        any_paper = any_paper || r.paper_force_N.has_value();
    }
    data.series.push_back(measured);
    if (any_paper)
        data.series.push_back(paper);
    chart_->setData(data);
}

void FinComparisonView::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) {
        retranslate();
        fillTable();
        updateChart();
    }
    QWidget::changeEvent(e);
}

void FinComparisonView::retranslate()
{
    hint_->setText(tr("Select sweep sessions recorded with different fins in the Sessions tab and press Compare fins. "
                      "Each row is the best regime the sweep found; the paper's value is shown for the simulated rig. "
                      "Swims and Note are yours: they are saved in the session's folder (fin_note.json)."));
    chart_->setToolTip(tr("Mean forward force at each fin's best regime; on the simulated rig the paper's value beside it"));
    table_->setHorizontalHeaderLabels({tr("Fin"), tr("Rig"), tr("Tests"), tr("a (deg)"), tr("b (deg)"), tr("f (Hz)"),
                                       tr("Forward (N)"), tr("Paper (N)"), tr("Swims"), tr("Note")});
}

}  // namespace finlab::ui
