#include "tuning/run_comparison.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "plot/plot_view.h"
#include "plot/series_overlay.h"
#include "session/output_lock.h"
#include "session/session_folder.h"
#include "wizards/run_folder.h"

namespace finlab::ui {

RunComparison::RunComparison(QWidget* parent) : QWidget(parent)
{
    setObjectName("runComparison");
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName("runTable");
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    plot_ = new PlotView(this);
    plot_->setObjectName("runOverlayPlot");
    plot_->setWindowSeconds(0.0);
    remove_ = new QPushButton(this);
    remove_->setObjectName("removeRun");
    save_ = new QPushButton(this);
    save_->setObjectName("saveRun");
    status_ = new QLabel(this);
    status_->setObjectName("runComparisonStatus");
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* table_box = new QWidget(this);
    auto* table_layout = new QVBoxLayout(table_box);
    table_layout->setContentsMargins(0, 0, 0, 0);
    table_layout->addWidget(table_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(save_);
    buttons->addWidget(remove_);
    buttons->addWidget(status_, 1);
    table_layout->addLayout(buttons);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(plot_);
    split->addWidget(table_box);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);

    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() == Name)
            updateOverlay();
    });
    connect(remove_, &QPushButton::clicked, this, [this] { removeSelected(); });
    connect(save_, &QPushButton::clicked, this, [this] { saveSelected(); });
    connect(table_, &QTableWidget::currentCellChanged, this, [this] { updateButtons(); });
    retranslate();
    updateButtons();
}

void RunComparison::setSessionsFolder(std::function<QString()> sessions_folder)
{
    sessions_folder_ = std::move(sessions_folder);
}

void RunComparison::addRun(TrackingRunRecord run)
{
    runs_.push_back(std::move(run));
    if (sessions_folder_ && runs_.back().saved_dir.isEmpty()) {
        QString error;
        const QString dir = makeSessionFolder(sessions_folder_(), QStringLiteral("track"), &error);
        OutputLock lock;  // held while saving, as Save run… does
        if (!dir.isEmpty())
            error = claimRunFolder(dir, RunFolderUse::NewSession, &lock);
        const bool saved = !dir.isEmpty() && error.isEmpty() && saveRun(runs_.size() - 1, dir, &error);
        if (!saved && !dir.isEmpty())
            QDir().rmdir(dir);  // the folder this call made, if nothing is in it
        if (saved)
            status_->setText(tr("%1 saved in %2").arg(runs_.back().name, QDir::toNativeSeparators(dir)));
        else
            status_->setText(tr("%1 is not saved: %2. Use Save run… to write it elsewhere.").arg(runs_.back().name, error));
    }
    const int row = table_->rowCount();
    table_->blockSignals(true);
    table_->setRowCount(row + 1);
    fillRow(row);
    table_->blockSignals(false);
    updateOverlay();
    updateButtons();
}

QString RunComparison::controllerTitle(const QString& controller)
{
    // "smith-ff-pi" -> "Smith-FF-PI", as the paper writes FF-PI.
    QStringList parts = controller.split(QLatin1Char('-'));
    for (QString& part : parts)
        part = part == QLatin1String("smith") ? QStringLiteral("Smith") : part.toUpper();
    return parts.join(QLatin1Char('-'));
}

void RunComparison::fillRow(int row)
{
    const TrackingRunRecord& r = runs_[row];
    const TrackingMetrics& m = r.result.metrics;
    auto f4 = [](double v) { return std::isfinite(v) ? QString::number(v, 'f', 4) : QStringLiteral("–"); };
    const PidGains& gains = r.config.pid.gains;
    const std::pair<QString, double> cells[ColumnCount] = {
        {QString(), NAN},  // the name and the tooltips are words: set in translateRow
        {controllerTitle(r.info.controller), NAN},
        {QString::number(gains.Kp, 'g', 4), gains.Kp},
        {QString::number(gains.Ki, 'g', 4), gains.Ki},
        {QString::number(gains.Kd, 'g', 4), gains.Kd},
        {r.config.reference.spec(), NAN},
        {f4(m.rmse_N), m.rmse_N},
        {f4(m.iae_Ns), m.iae_Ns},
        {f4(m.max_abs_error_N), m.max_abs_error_N},
        {f4(m.rmse_after_first_cycle_N), m.rmse_after_first_cycle_N},
        {QString::number(m.saturated_s, 'f', 2), m.saturated_s}};
    for (int c = 0; c < ColumnCount; ++c) {
        auto* item = new QTableWidgetItem(cells[c].first);
        item->setData(Qt::UserRole, cells[c].second);  // the unrounded figure
        if (c == Name) {
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(Qt::Checked);
        } else if (c != Controller && c != Reference) {
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        }
        table_->setItem(row, c, item);
    }
    translateRow(row);
}

void RunComparison::translateRow(int row)
{
    const TrackingRunRecord& r = runs_[row];
    if (QTableWidgetItem* name = table_->item(row, Name)) {
        name->setText(r.result.completed ? r.name : tr("%1 (stopped)").arg(r.name));
        name->setToolTip(r.saved_dir.isEmpty() ? tr("Not saved")
                                               : tr("Saved in %1").arg(QDir::toNativeSeparators(r.saved_dir)));
    }
    if (QTableWidgetItem* controller = table_->item(row, Controller))
        controller->setToolTip(tr("On the command line: finlab track --controller %1").arg(r.info.controller));
}

void RunComparison::updateOverlay()
{
    std::vector<OverlaySeries> series;
    QList<SeriesSpec> specs;
    int reference_run = -1;
    for (int i = 0; i < int(runs_.size()); ++i) {
        if (table_->item(i, Name)->checkState() != Qt::Checked)
            continue;
        reference_run = i;
        OverlaySeries s{QStringLiteral("run%1").arg(i), {}, {}};
        for (const TrackingRow& row : runs_[i].result.rows) {
            s.t.push_back(row.t_s);
            s.y.push_back(row.forward_cycle_N);
        }
        series.push_back(std::move(s));
        specs.append({series.back().column, runs_[i].name});
    }
    if (reference_run >= 0) {
        OverlaySeries ref{QStringLiteral("reference"), {}, {}};
        for (const TrackingRow& row : runs_[reference_run].result.rows) {
            ref.t.push_back(row.t_s);
            ref.y.push_back(row.reference_N);
        }
        series.insert(series.begin(), std::move(ref));
        specs.prepend({QStringLiteral("reference"), tr("reference (%1)").arg(runs_[reference_run].config.reference.spec())});
    }
    history_ = overlaySeries(QStringLiteral("t_s"), series);
    plot_->setSource(&history_, QStringLiteral("t_s"), specs);
    plot_->setAxisTitles(tr("t (s)"), tr("forward cycle mean (N)"));
    plot_->invalidate();
    plot_->refresh();
}

void RunComparison::removeSelected()
{
    const int row = table_->currentRow();
    if (row < 0 || row >= int(runs_.size()))
        return;
    runs_.erase(runs_.begin() + row);
    table_->removeRow(row);
    updateOverlay();
    updateButtons();
}

int RunComparison::unsavedRuns() const
{
    return int(std::count_if(runs_.begin(), runs_.end(), [](const TrackingRunRecord& r) { return r.saved_dir.isEmpty(); }));
}

bool RunComparison::saveRun(std::size_t index, const QString& dir, QString* error)
{
    if (index >= runs_.size()) {
        *error = tr("There is no run %1").arg(index + 1);
        return false;
    }
    TrackingRunRecord& r = runs_[index];
    if (!saveTrackingRun(dir, r.info, r.config, r.result, error))
        return false;
    r.saved_dir = dir;
    const QSignalBlocker quiet(table_);  // a tooltip changes no plot
    translateRow(int(index));
    return true;
}

QString RunComparison::statusText() const { return status_->text(); }

void RunComparison::saveSelected()
{
    const int row = table_->currentRow();
    if (row < 0 || row >= int(runs_.size()))
        return;
    const QString start = runs_[row].saved_dir.isEmpty() ? QString() : QFileInfo(runs_[row].saved_dir).path();
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Save %1 into a folder").arg(runs_[row].name), start);
    if (!dir.isEmpty())
        saveSelectedInto(dir);
}

void RunComparison::saveSelectedInto(const QString& dir)
{
    const int row = table_->currentRow();
    if (row < 0 || row >= int(runs_.size()))
        return;
    // Held while saving: a folder that `finlab track --out` or a wizard is writing is refused.
    OutputLock lock;
    if (const QString taken = claimRunFolder(dir, RunFolderUse::ExistingSession, &lock); !taken.isEmpty()) {
        status_->setText(taken);
        return;
    }
    const QDir d(dir);
    const bool tracking = d.exists("track.csv") || d.exists("metrics.json");
    if (const QString file = sessionFileIn(dir); !file.isEmpty() && !tracking) {
        // A sweep's, a step test's or a recording's: the run's files are not mixed into it.
        status_->setText(tr("%1 holds another session (%2); choose another folder.").arg(QDir::toNativeSeparators(dir), file));
        return;
    }
    if (tracking &&
        QMessageBox::question(this, tr("Replace the run?"),
                              tr("%1 already holds a tracking run. Replace its track.csv and metrics.json?")
                                  .arg(QDir::toNativeSeparators(dir))) !=
            QMessageBox::Yes)
        return;
    QString error;
    if (saveRun(std::size_t(row), dir, &error))
        status_->setText(tr("Saved %1 to %2").arg(runs_[row].name, QDir::toNativeSeparators(dir)));
    else
        status_->setText(error);
}

void RunComparison::updateButtons()
{
    const int row = table_->currentRow();
    const bool selected = row >= 0 && row < int(runs_.size());
    save_->setEnabled(selected);
    remove_->setEnabled(selected);
}

void RunComparison::changeEvent(QEvent* e)
{
    QWidget::changeEvent(e);
    if (e->type() == QEvent::LanguageChange)
        retranslate();
}

void RunComparison::retranslate()
{
    table_->setHorizontalHeaderLabels({tr("Run"), tr("Controller"), tr("Kp"), tr("Ki"), tr("Kd"), tr("Reference"),
                                       tr("RMSE (N)"), tr("IAE (N s)"), tr("Max |e| after 1st cycle (N)"),
                                       tr("RMSE after 1st cycle (N)"), tr("Saturated (s)")});
    remove_->setText(tr("Remove run"));
    remove_->setToolTip(tr("Remove the selected run from the comparison; its session folder stays"));
    save_->setText(tr("Save run…"));
    save_->setToolTip(tr("Write the selected run into a folder as finlab track --out does (track.csv, metrics.json); "
                         "the Sessions browser and finlab report open it"));
    plot_->setToolTip(tr("The reference and the measured cycle-mean forward force of every ticked run"));
    plot_->setTitle(tr("Runs on the rig: reference and measured force"));
    {
        const QSignalBlocker quiet(table_);  // the names' words change, not which runs are ticked
        for (int row = 0; row < table_->rowCount(); ++row)
            translateRow(row);
    }
    updateOverlay();  // the axes' titles and the reference's legend entry, runs or none
}

}  // namespace finlab::ui
