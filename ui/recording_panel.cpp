#include "recording_panel.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "session/rig_session.h"

namespace finlab::ui {

RecordingPanel::RecordingPanel(RigSession* session, std::function<QJsonObject()> parameters, QWidget* parent)
    : QWidget(parent), session_(session), parameters_(std::move(parameters))
{
    setObjectName("recordingPanel");
    folder_label_ = new QLabel(this);
    folder_ = new QLineEdit(this);
    folder_->setObjectName("recordFolder");
    folder_->setText(defaultFolder());
    browse_ = new QPushButton(this);
    browse_->setObjectName("browseFolderButton");
    notes_label_ = new QLabel(this);
    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName("recordNotes");
    notes_->setMaximumHeight(70);
    record_ = new QPushButton(this);
    record_->setObjectName("recordButton");
    open_ = new QPushButton(this);
    open_->setObjectName("openRecordingButton");
    state_ = new QLabel(this);
    state_->setObjectName("recordState");
    state_->setWordWrap(true);
    state_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* folder_row = new QHBoxLayout;
    folder_row->addWidget(folder_, 1);
    folder_row->addWidget(browse_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(record_);
    buttons->addWidget(open_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(folder_label_);
    layout->addLayout(folder_row);
    layout->addWidget(notes_label_);
    layout->addWidget(notes_);
    layout->addLayout(buttons);
    layout->addWidget(state_);
    layout->addStretch();

    connect(browse_, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for recording sessions"), folder_->text());
        if (!dir.isEmpty())
            folder_->setText(dir);
    });
    connect(record_, &QPushButton::clicked, this, [this] {
        if (session_->isRecording())
            stopRecording();
        else
            startRecording();
    });
    connect(open_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a recording"), folder_->text(),
                                                          tr("CSV files (*.csv);;All files (*)"));
        if (!path.isEmpty())
            openReplay(path);
    });
    connect(session_, &RigSession::recordingChanged, this, &RecordingPanel::updateState);
    connect(session_, &RigSession::connectionChanged, this, &RecordingPanel::updateState);
    retranslate();
}

QString RecordingPanel::defaultFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).filePath("FinLab");
}

QString RecordingPanel::baseFolder() const
{
    const QString folder = folder_->text().trimmed();
    return folder.isEmpty() ? defaultFolder() : folder;  // never the working directory by accident
}
void RecordingPanel::setBaseFolder(const QString& folder) { folder_->setText(folder); }
QString RecordingPanel::notes() const { return notes_->toPlainText(); }
void RecordingPanel::setNotes(const QString& notes) { notes_->setPlainText(notes); }

bool RecordingPanel::startRecording()
{
    QString error;
    if (!session_->startRecording(baseFolder(), notes(), parameters_(), &error)) {
        emit message(tr("Cannot record: %1").arg(error));
        return false;
    }
    emit message(tr("Recording into %1").arg(session_->recordingFolder()));
    return true;
}

bool RecordingPanel::stopRecording()
{
    QString error;
    const QString csv = session_->recordingCsv();
    quint64 rows = 0;
    if (!session_->stopRecording(notes(), &error, &rows)) {
        emit message(tr("Recording stopped with an error: %1").arg(error));
        return false;
    }
    emit message(tr("Recorded %1 samples to %2").arg(rows).arg(csv));
    return true;
}

bool RecordingPanel::openReplay(const QString& csv_path)
{
    // A replay replaces the live rig: never without the operator's word while one is connected.
    if (session_->isConnected()) {
        const QString leaves = session_->isRecording()
                                   ? tr("The recording in progress is stopped, with every sample kept; the tail is centred "
                                        "and the rig disconnected.")
                                   : tr("The tail is centred and the rig disconnected.");
        if (QMessageBox::question(this, tr("Open a recording"),
                                  tr("Replaying %1 leaves the live rig. %2").arg(QFileInfo(csv_path).fileName(), leaves),
                                  QMessageBox::Open | QMessageBox::Cancel, QMessageBox::Cancel)
            != QMessageBox::Open)
            return false;
        if (session_->isRecording())
            stopRecording();
    }
    QString error;
    if (!session_->openReplay(csv_path, &error)) {
        emit message(tr("Cannot open: %1").arg(error));
        return false;
    }
    emit message(tr("Replaying %1 (%2 samples)").arg(csv_path).arg(session_->history().rows()));
    updateState();
    return true;
}

void RecordingPanel::updateState()
{
    const bool recording = session_->isRecording();
    record_->setText(recording ? tr("Stop recording") : tr("Record"));
    record_->setEnabled(recording || session_->isConnected());
    open_->setEnabled(!recording);
    folder_->setEnabled(!recording);
    browse_->setEnabled(!recording);
    if (recording)
        state_->setText(tr("Recording: %1 samples in %2").arg(session_->recordedRows()).arg(session_->recordingFolder()));
    else if (!session_->replayPath().isEmpty() && !session_->isConnected())
        state_->setText(tr("Replay of %1").arg(session_->replayPath()));
    else
        state_->setText(tr("Not recording"));
}

void RecordingPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(e);
}

void RecordingPanel::retranslate()
{
    folder_label_->setText(tr("Sessions folder:"));
    folder_->setToolTip(tr("Each recording gets its own folder in here, named after its start time"));
    browse_->setText(tr("Browse…"));
    browse_->setToolTip(tr("Choose the folder for recording sessions"));
    notes_label_->setText(tr("Notes:"));
    notes_->setToolTip(tr("Free text saved as notes.txt next to the samples (editable while recording)"));
    open_->setText(tr("Open recording…"));
    open_->setToolTip(tr("Open a recorded samples CSV and replay it through the plots (Ctrl+O)"));
    record_->setToolTip(tr("Start or stop recording every sample into a new session folder (Ctrl+R)"));
    state_->setToolTip(tr("What is being recorded or replayed"));
    updateState();
}

}  // namespace finlab::ui
