#pragma once
// The past sessions under the sessions folders (the Recording panel's folder and any folder the
// operator adds): date, kind, fin, rig, tests or duration, status, notes, read from each folder's
// files (core/session/session_info.h). Opens a recording (or a run's samples) in the main plots,
// writes the PDF report of a session, edits its notes, and hands sweeps to the fin comparison.
#include <QWidget>
#include <vector>

#include "session/session_info.h"

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace finlab::ui {

class SessionsBrowser : public QWidget {
    Q_OBJECT
public:
    explicit SessionsBrowser(QWidget* parent = nullptr);

    // The folders searched for sessions (each with its sub-folders, two levels down).
    void setFolders(const QStringList& folders);
    const QStringList& folders() const { return folders_; }
    // Re-reads every folder; keeps the selection when the session is still there.
    void refresh();
    const std::vector<SessionInfo>& sessions() const { return sessions_; }
    // Selects the row of the session in `dir`; false when it is not listed.
    bool selectSession(const QString& dir);
    std::vector<SessionInfo> selectedSessions() const;

    // What Open does for the current session: replays its samples in the main plots, or hands
    // a sweep to the sweep view when one is connected to openSweepRequested.
    bool openCurrent();
    // The PDF report of the current session to `path`.
    bool writeReport(const QString& path, int* pages, QString* error) const;

signals:
    // A samples CSV to replay in the main plots (RigSession::openReplay).
    void openRecordingRequested(const QString& csv_path);
    // A sweep session folder, for the sweep results view.
    void openSweepRequested(const QString& dir);
    // A session folder, for the fitted-model view (ModelView::openSession).
    void openModelsRequested(const QString& dir);
    // Sweep session folders to compare in the fin table.
    void compareFinsRequested(const QStringList& dirs);
    // The operator added a folder through the dialog.
    void folderAdded(const QString& folder);
    void message(const QString& text);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void fillTable();
    void updateActions();
    void showCurrentNotes();
    void saveNotes();
    void reportDialog();
    void addFolderDialog();
    const SessionInfo* current() const;
    QString kindText(SessionKind kind) const;
    QString sizeText(const SessionInfo& s) const;

    QStringList folders_;
    std::vector<SessionInfo> sessions_;
    QLabel* folders_label_;
    QTableWidget* table_;
    QPushButton* add_folder_;
    QPushButton* refresh_;
    QPushButton* open_;
    QPushButton* models_;
    QPushButton* report_;
    QPushButton* compare_;
    QLabel* notes_label_;
    QPlainTextEdit* notes_;
    QPushButton* save_notes_;
};

}  // namespace finlab::ui
