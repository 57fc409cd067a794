#include "sessions/sessions_browser.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QMetaMethod>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "rig/sim/fin_preset.h"
#include "session/session_report.h"
#include "sessions/report_pdf.h"

namespace finlab::ui {

namespace {
enum Column { kDate, kKind, kFin, kRig, kSize, kStatus, kNotes, kFolder, kColumns };
}

SessionsBrowser::SessionsBrowser(QWidget* parent) : QWidget(parent)
{
    setObjectName("sessionsBrowser");
    folders_label_ = new QLabel(this);
    folders_label_->setWordWrap(true);
    table_ = new QTableWidget(0, kColumns, this);
    table_->setObjectName("sessionsTable");
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(false);

    auto button = [this](const char* name) {
        auto* b = new QPushButton(this);
        b->setObjectName(name);
        return b;
    };
    add_folder_ = button("addFolderButton");
    refresh_ = button("refreshSessionsButton");
    open_ = button("openSessionButton");
    models_ = button("openModelsButton");
    report_ = button("reportButton");
    compare_ = button("compareFinsButton");
    notes_label_ = new QLabel(this);
    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName("sessionNotes");
    notes_->setMaximumHeight(90);
    save_notes_ = button("saveNotesButton");

    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {add_folder_, refresh_})
        buttons->addWidget(b);
    buttons->addStretch();
    for (QPushButton* b : {open_, models_, report_, compare_})
        buttons->addWidget(b);
    auto* notes_row = new QHBoxLayout;
    notes_row->addWidget(notes_, 1);
    notes_row->addWidget(save_notes_, 0, Qt::AlignTop);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(folders_label_);
    layout->addWidget(table_, 1);
    layout->addLayout(buttons);
    layout->addWidget(notes_label_);
    layout->addLayout(notes_row);

    connect(add_folder_, &QPushButton::clicked, this, &SessionsBrowser::addFolderDialog);
    connect(refresh_, &QPushButton::clicked, this, &SessionsBrowser::refresh);
    connect(open_, &QPushButton::clicked, this, &SessionsBrowser::openCurrent);
    connect(models_, &QPushButton::clicked, this, [this] {
        if (const SessionInfo* s = current())
            emit openModelsRequested(s->dir);
    });
    connect(report_, &QPushButton::clicked, this, &SessionsBrowser::reportDialog);
    connect(compare_, &QPushButton::clicked, this, [this] {
        QStringList dirs;
        for (const SessionInfo& s : selectedSessions())
            if (s.kind == SessionKind::Sweep && s.tests > 0)
                dirs << s.dir;
        emit compareFinsRequested(dirs);
    });
    connect(save_notes_, &QPushButton::clicked, this, &SessionsBrowser::saveNotes);
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        updateActions();
        showCurrentNotes();
    });
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this] { openCurrent(); });
    retranslate();
    updateActions();
}

void SessionsBrowser::setFolders(const QStringList& folders)
{
    folders_.clear();
    for (const QString& f : folders)
        if (!f.isEmpty() && !folders_.contains(QDir(f).absolutePath()))
            folders_ << QDir(f).absolutePath();
    retranslate();
    refresh();
}

void SessionsBrowser::refresh()
{
    const SessionInfo* was = current();
    const QString keep = was ? was->dir : QString();
    sessions_.clear();
    QStringList problems;
    for (const QString& folder : folders_) {
        std::vector<SessionInfo> found = findSessions(folder, 2, &problems);
        for (SessionInfo& s : found)
            if (std::none_of(sessions_.begin(), sessions_.end(), [&](const SessionInfo& x) { return x.dir == s.dir; }))
                sessions_.push_back(std::move(s));
    }
    std::stable_sort(sessions_.begin(), sessions_.end(),
                     [](const SessionInfo& x, const SessionInfo& y) { return x.started > y.started; });
    fillTable();
    if (!keep.isEmpty())
        selectSession(keep);
    for (const QString& p : problems)
        emit message(tr("Skipped: %1").arg(p));
    updateActions();
}

QString SessionsBrowser::kindText(SessionKind kind) const
{
    switch (kind) {
    case SessionKind::Recording: return tr("recording");
    case SessionKind::Sweep: return tr("sweep");
    case SessionKind::Step: return tr("step test");
    case SessionKind::Modulated: return tr("modulated sweep");
    case SessionKind::Tracking: return tr("tracking run");
    }
    return {};
}

QString SessionsBrowser::sizeText(const SessionInfo& s) const
{
    if (s.kind == SessionKind::Sweep)
        return s.planned_tests > 0 ? tr("%1 of %2 tests").arg(s.tests).arg(s.planned_tests) : tr("%1 tests done").arg(s.tests);
    if (!std::isfinite(s.duration_s))
        return QStringLiteral("–");
    return s.duration_s < 120.0 ? tr("%1 s").arg(s.duration_s, 0, 'f', 1)
                                : tr("%1 min").arg(s.duration_s / 60.0, 0, 'f', 1);
}

void SessionsBrowser::fillTable()
{
    table_->clearContents();
    table_->setRowCount(int(sessions_.size()));
    for (int row = 0; row < int(sessions_.size()); ++row) {
        const SessionInfo& s = sessions_[std::size_t(row)];
        const FinPreset* preset = findFinPreset(s.fin);
        const QString notes = s.notes.simplified();
        const QStringList cells{s.started.isValid() ? s.started.toLocalTime().toString("yyyy-MM-dd HH:mm:ss") : QStringLiteral("–"),
                                kindText(s.kind),
                                preset ? preset->label : s.fin,
                                s.rig,
                                sizeText(s),
                                s.status == SessionStatus::Complete ? tr("complete") : tr("interrupted"),
                                notes.left(80),
                                QDir(s.dir).dirName()};
        for (int c = 0; c < kColumns; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == kFolder || c == kNotes)
                item->setToolTip(c == kFolder ? s.dir : s.notes);
            if (c == kStatus && s.status == SessionStatus::Interrupted)
                item->setForeground(QColor(0xb0, 0x40, 0x00));
            table_->setItem(row, c, item);
        }
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setSectionResizeMode(kNotes, QHeaderView::Interactive);
    table_->setColumnWidth(kNotes, std::min(table_->columnWidth(kNotes), 260));
}

bool SessionsBrowser::selectSession(const QString& dir)
{
    const QString wanted = QDir(dir).absolutePath();
    for (int row = 0; row < int(sessions_.size()); ++row)
        if (sessions_[std::size_t(row)].dir == wanted) {
            table_->selectRow(row);
            table_->setCurrentCell(row, 0);
            return true;
        }
    return false;
}

std::vector<SessionInfo> SessionsBrowser::selectedSessions() const
{
    std::vector<SessionInfo> out;
    for (const QModelIndex& i : table_->selectionModel()->selectedRows())
        if (std::size_t(i.row()) < sessions_.size())
            out.push_back(sessions_[std::size_t(i.row())]);
    return out;
}

const SessionInfo* SessionsBrowser::current() const
{
    const int row = table_->currentRow();
    if (row < 0 || std::size_t(row) >= sessions_.size() || !table_->selectionModel()->isRowSelected(row, {}))
        return nullptr;
    return &sessions_[std::size_t(row)];
}

void SessionsBrowser::updateActions()
{
    const SessionInfo* s = current();
    const bool sweep_view = isSignalConnected(QMetaMethod::fromSignal(&SessionsBrowser::openSweepRequested));
    const bool has_samples = s && QFile::exists(QDir(s->dir).filePath("samples.csv"));
    open_->setEnabled(s && ((s->kind == SessionKind::Sweep && (sweep_view || has_samples))
                            || (s->kind != SessionKind::Sweep && s->kind != SessionKind::Tracking && has_samples)));
    // The fitted-model view exists only when the window connects it.
    models_->setVisible(isSignalConnected(QMetaMethod::fromSignal(&SessionsBrowser::openModelsRequested)));
    models_->setEnabled(s && s->kind != SessionKind::Recording && s->kind != SessionKind::Tracking);
    report_->setEnabled(s != nullptr);
    const std::vector<SessionInfo> selected = selectedSessions();
    compare_->setEnabled(std::any_of(selected.begin(), selected.end(), [](const SessionInfo& x) {
        return x.kind == SessionKind::Sweep && x.tests > 0;
    }));
    notes_->setEnabled(s != nullptr);
    save_notes_->setEnabled(s != nullptr);
}

bool SessionsBrowser::openCurrent()
{
    const SessionInfo* s = current();
    if (!s || !open_->isEnabled())
        return false;
    if (s->kind == SessionKind::Sweep && isSignalConnected(QMetaMethod::fromSignal(&SessionsBrowser::openSweepRequested)))
        emit openSweepRequested(s->dir);
    else
        emit openRecordingRequested(QDir(s->dir).filePath("samples.csv"));
    return true;
}

void SessionsBrowser::showCurrentNotes()
{
    const SessionInfo* s = current();
    notes_->setPlainText(s ? s->notes : QString());
}

void SessionsBrowser::saveNotes()
{
    const int row = table_->currentRow();
    if (!current())
        return;
    SessionInfo& s = sessions_[std::size_t(row)];
    QString error;
    if (!writeSessionNotes(s.dir, notes_->toPlainText(), &error)) {
        QMessageBox::warning(this, tr("Notes"), error);
        return;
    }
    s.notes = notes_->toPlainText();
    table_->item(row, kNotes)->setText(s.notes.simplified().left(80));
    table_->item(row, kNotes)->setToolTip(s.notes);
    emit message(tr("Notes saved in %1").arg(s.dir));
}

bool SessionsBrowser::writeReport(const QString& path, int* pages, QString* error) const
{
    const SessionInfo* s = current();
    if (!s) {
        *error = tr("no session selected");
        return false;
    }
    SessionInfo fresh;  // re-read: a run may have gone on since the list was filled
    SessionReport report;
    return readSessionInfo(s->dir, &fresh, error) && buildSessionReport(fresh, &report, error)
           && writeReportPdf(report, path, pages, error);
}

void SessionsBrowser::reportDialog()
{
    const SessionInfo* s = current();
    if (!s)
        return;
    const QString suggested = QDir(s->dir).filePath(QStringLiteral("report-%1.pdf").arg(QDir(s->dir).dirName()));
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the session's report"), suggested, tr("PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    int pages = 0;
    QString error;
    if (writeReport(path, &pages, &error))
        emit message(tr("Report written to %1 (pages: %2)").arg(path).arg(pages));
    else
        QMessageBox::warning(this, tr("Report"), error);
}

void SessionsBrowser::addFolderDialog()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Add a sessions folder"),
                                                             folders_.isEmpty() ? QDir::homePath() : folders_.last());
    if (folder.isEmpty())
        return;
    QStringList now = folders_;
    now << folder;
    setFolders(now);
    emit folderAdded(QDir(folder).absolutePath());
}

void SessionsBrowser::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) {
        retranslate();
        fillTable();
    }
    QWidget::changeEvent(e);
}

void SessionsBrowser::retranslate()
{
    folders_label_->setText(folders_.isEmpty() ? tr("No sessions folder: choose one in the Recording panel or add one.")
                                               : tr("Sessions in: %1").arg(folders_.join(QStringLiteral("; "))));
    table_->setHorizontalHeaderLabels(
        {tr("Date/time"), tr("Kind"), tr("Fin"), tr("Rig"), tr("Tests / duration"), tr("Status"), tr("Notes"), tr("Folder")});
    add_folder_->setText(tr("Add folder…"));
    add_folder_->setToolTip(tr("List the sessions of another folder too"));
    refresh_->setText(tr("Refresh"));
    refresh_->setToolTip(tr("Read the sessions folders again"));
    notes_->setToolTip(tr("Free text saved as notes.txt in the session's folder"));
    open_->setText(tr("Open"));
    open_->setToolTip(tr("Show the session's samples in the main plots (double-click does the same)"));
    models_->setText(tr("Models…"));
    models_->setToolTip(tr("Fit and view the models of this session"));
    report_->setText(tr("Report…"));
    report_->setToolTip(tr("Write a PDF report of the session: metadata, notes, plots and tables"));
    compare_->setText(tr("Compare fins"));
    compare_->setToolTip(tr("Put the selected sweeps side by side in the fin table"));
    notes_label_->setText(tr("Notes of the selected session:"));
    save_notes_->setText(tr("Save notes"));
    save_notes_->setToolTip(tr("Write the notes into the session's notes.txt"));
}

}  // namespace finlab::ui
