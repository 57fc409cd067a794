#include "wizards/sweep_results_page.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <set>

#include "io/csv_writer.h"
#include "wizards/heatmap_view.h"
#include "wizards/sweep_preview_page.h"
#include "wizards/sweep_wizard.h"

namespace finlab::ui {

SweepResultsPage::SweepResultsPage(SweepWizard* wizard) : QWizardPage(wizard), wizard_(wizard)
{
    setTitle(tr("Results"));
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    offset_ = new QComboBox;
    forward_ = new HeatmapView;
    lateral_ = new HeatmapView;
    table_ = new QTableWidget;
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    auto* csv = new QPushButton(tr("Export results CSV…"));
    auto* images = new QPushButton(tr("Export heatmaps…"));
    connect(csv, &QPushButton::clicked, this, &SweepResultsPage::exportCsvDialog);
    connect(images, &QPushButton::clicked, this, &SweepResultsPage::exportImagesDialog);
    connect(offset_, &QComboBox::activated, this, [this](int i) { showOffset(offset_->itemData(i).toDouble()); });

    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Offset b:")));
    bar->addWidget(offset_);
    bar->addStretch(1);
    bar->addWidget(csv);
    bar->addWidget(images);
    auto* maps = new QWidget;
    auto* maps_layout = new QHBoxLayout(maps);
    maps_layout->setContentsMargins(0, 0, 0, 0);
    maps_layout->addWidget(forward_);
    maps_layout->addWidget(lateral_);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(maps);
    split->addWidget(table_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addLayout(bar);
    layout->addWidget(split, 1);
}

void SweepResultsPage::initializePage()
{
    const SweepWizardState& state = wizard_->state();
    const SweepSummary& s = state.summary;
    const TestResult& best = s.best;
    QString text = tr("<b>%1 tests</b>, tank time %2. <b>Best regime</b> (★): a = %3 deg, b = %4 deg, f = %5 Hz, "
                      "forward %6 N. Negative forward force in %7 % of the tests.")
                       .arg(s.tests)
                       .arg(formatTankTime(s.experiment_time_s))
                       .arg(best.waveform.a_deg)
                       .arg(best.waveform.b_deg)
                       .arg(best.waveform.f_hz)
                       .arg(best.forward_N, 0, 'f', 4)
                       .arg(100.0 * s.negative_share, 0, 'f', 1);
    if (s.controllable) {
        const ControllableRange& c = *s.controllable;
        const QString side = !c.side_follows_b ? tr("not tested")
                             : *c.side_follows_b ? tr("yes (r = %1)").arg(c.side_correlation, 0, 'f', 3)
                                                 : tr("no (r = %1)").arg(c.side_correlation, 0, 'f', 3);
        text += QLatin1String("<br>")
                + tr("<b>Controllable</b> (dashed outline): f = %1 Hz (band %2–%3 Hz), a from %4 to %5 deg, slope %6 N/deg; "
                     "side force follows b: %7.")
                      .arg(c.f_hz).arg(s.band_f_min_hz).arg(s.band_f_max_hz).arg(c.a_min_deg).arg(c.a_max_deg)
                      .arg(c.slope_N_per_deg, 0, 'f', 4).arg(side);
    } else {
        text += QLatin1String("<br>") + tr("<b>Controllable</b>: no frequency qualifies.");
    }
    summary_->setText(text);

    std::set<double> offsets;
    for (const TestResult& r : state.results)
        offsets.insert(r.waveform.b_deg);
    offset_->clear();
    for (double b : offsets)
        offset_->addItem(tr("%1 deg").arg(b), b);
    // The best regime's offset first: that is where the operator looks.
    const int at = offset_->findData(best.waveform.b_deg);
    offset_->setCurrentIndex(std::max(0, at));

    const QStringList columns = resultCsvColumns();
    const QStringList headers = columnHeaders();
    Q_ASSERT(headers.size() == columns.size());  // columnHeaders() follows resultCsvColumns()
    table_->clear();
    table_->setColumnCount(static_cast<int>(columns.size()));
    for (int c = 0; c < static_cast<int>(columns.size()); ++c) {
        // The header an operator reads; the tooltip names the column of the results CSV.
        auto* header = new QTableWidgetItem(c < headers.size() ? headers[c] : columns[c]);
        header->setToolTip(tr("Column \"%1\" of results.csv").arg(columns[c]));
        table_->setHorizontalHeaderItem(c, header);
    }
    table_->setRowCount(static_cast<int>(state.results.size()));
    for (int row = 0; row < static_cast<int>(state.results.size()); ++row) {
        const std::vector<double> values = resultCsvRow(state.results[row]);
        for (int c = 0; c < static_cast<int>(values.size()); ++c) {
            auto* item = new QTableWidgetItem(cellText(columns[c], values[c]));
            item->setData(Qt::UserRole, values[c]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, c, item);
        }
        if (state.results[row].index == best.index)
            for (int c = 0; c < table_->columnCount(); ++c)
                table_->item(row, c)->setBackground(QColor(255, 236, 150));
    }
    if (offset_->count() > 0)
        showOffset(offset_->currentData().toDouble());
}

QString SweepResultsPage::cellText(const QString& column, double value)
{
    // Fixed decimals by the column's unit, so a column's figures line up by their decimal point:
    // forces to 0.1 mN, angles to 0.1 deg, frequencies to 0.01 Hz, counts whole. The unrounded
    // figure is the item's data (and in results.csv).
    if (!std::isfinite(value))
        return QStringLiteral("–");
    const int decimals = column.endsWith(QLatin1String("_N"))     ? 4
                         : column.endsWith(QLatin1String("_deg")) ? 1
                         : column.endsWith(QLatin1String("_Hz"))  ? 2
                                                                  : 0;
    const QString text = QString::number(value, 'f', decimals);
    // A side force of -3e-5 N is "0.0000", not "-0.0000".
    return text.toDouble() == 0.0 ? QString::number(0.0, 'f', decimals) : text;
}

QStringList SweepResultsPage::columnHeaders()
{
    // In the order of resultCsvColumns(). "Test" is the index the session's files use (from 0).
    return {tr("Test"),          tr("a (deg)"),     tr("b (deg)"),     tr("f (Hz)"),
            tr("Forward (N)"),   tr("Side (N)"),    tr("Forward SD (N)"), tr("Side SD (N)"),
            tr("Magnitude (N)"), tr("Angle (deg)"), tr("Cycles"),      tr("Samples")};
}

void SweepResultsPage::showOffset(double b_deg)
{
    const SweepWizardState& state = wizard_->state();
    std::vector<HeatCell> forward, lateral;
    for (const TestResult& r : state.results)
        if (std::abs(r.waveform.b_deg - b_deg) < 1e-9) {
            forward.push_back({r.waveform.f_hz, r.waveform.a_deg, r.forward_N});
            lateral.push_back({r.waveform.f_hz, r.waveform.a_deg, r.lateral_N});
        }
    const SweepPlan& plan = state.plan;
    forward_->setCells(forward, plan.f.step, plan.a.step);
    lateral_->setCells(lateral, plan.f.step, plan.a.step);
    forward_->setTitles(tr("Mean forward force, b = %1 deg").arg(b_deg), tr("f (Hz)"), tr("a (deg)"), tr("forward (N)"));
    lateral_->setTitles(tr("Mean side force, b = %1 deg").arg(b_deg), tr("f (Hz)"), tr("a (deg)"), tr("lateral (N)"));
    const TestResult& best = state.summary.best;
    std::optional<QPointF> marker;
    if (std::abs(best.waveform.b_deg - b_deg) < 1e-9)
        marker = QPointF(best.waveform.f_hz, best.waveform.a_deg);
    forward_->setMarker(marker);
    lateral_->setMarker(marker);
    // The controllable ranges are found at the offset closest to 0; outline them there.
    std::vector<HeatOutline> outline;
    double closest = 1e9;
    for (int i = 0; i < offset_->count(); ++i)
        if (std::abs(offset_->itemData(i).toDouble()) < std::abs(closest))
            closest = offset_->itemData(i).toDouble();
    if (std::abs(closest - b_deg) < 1e-9)
        for (const ControllableRange& c : state.summary.ranges)
            outline.push_back({c.f_hz, c.a_min_deg, c.a_max_deg});
    forward_->setOutline(outline);
    lateral_->setOutline(outline);
    const int index = offset_->findData(b_deg);
    if (index >= 0)
        offset_->setCurrentIndex(index);
}

bool SweepResultsPage::exportResultsCsv(const QString& path, QString* error) const
{
    CsvWriter csv;
    if (!csv.open(path, error))
        return false;
    csv.writeHeader(resultCsvColumns());
    for (const TestResult& r : wizard_->state().results)
        csv.writeRow(resultCsvRow(r));
    return csv.close(error);
}

bool SweepResultsPage::exportHeatmaps(const QString& path, QSize size, QString* error) const
{
    const QFileInfo info(path);
    const QString base = info.path() + QLatin1Char('/') + info.completeBaseName();
    const QString suffix = info.suffix().isEmpty() ? QStringLiteral("png") : info.suffix();
    return forward_->exportImage(base + QStringLiteral("_forward.") + suffix, size, error)
           && lateral_->exportImage(base + QStringLiteral("_lateral.") + suffix, size, error);
}

void SweepResultsPage::exportCsvDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export results CSV"),
                                                      wizard_->state().dir + QStringLiteral("/results_export.csv"),
                                                      tr("CSV (*.csv)"));
    QString error;
    if (!path.isEmpty() && !exportResultsCsv(path, &error))
        QMessageBox::warning(this, tr("Export results CSV"), error);
}

void SweepResultsPage::exportImagesDialog()
{
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export heatmaps"), wizard_->state().dir + QStringLiteral("/heatmap.png"), tr("Images (*.png *.svg)"));
    QString error;
    if (!path.isEmpty() && !exportHeatmaps(path, QSize(1200, 900), &error))
        QMessageBox::warning(this, tr("Export heatmaps"), error);
}

}  // namespace finlab::ui
