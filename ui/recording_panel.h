#pragma once
// Recording into a session folder (samples.csv as `finlab record` writes it, and notes.txt),
// and opening a recorded file to replay it through the same plots.
#include <QJsonObject>
#include <QWidget>
#include <functional>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class RecordingPanel : public QWidget {
    Q_OBJECT
public:
    // `parameters` gives what the run is asked to do (a, b, f, tow speed) at the start.
    RecordingPanel(RigSession* session, std::function<QJsonObject()> parameters, QWidget* parent = nullptr);

    // The sessions folder: recordings, the experiment wizards' sessions and the tuning panel's
    // rig runs go in here. A blank field means the default (Documents/FinLab).
    QString baseFolder() const;
    static QString defaultFolder();
    void setBaseFolder(const QString& folder);
    QString notes() const;
    void setNotes(const QString& notes);

    bool startRecording();
    bool stopRecording();
    bool openReplay(const QString& csv_path);
    void updateState();

signals:
    void message(const QString& text);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();

    RigSession* session_;
    std::function<QJsonObject()> parameters_;
    QLabel* folder_label_;
    QLineEdit* folder_;
    QPushButton* browse_;
    QLabel* notes_label_;
    QPlainTextEdit* notes_;
    QPushButton* record_;
    QPushButton* open_;
    QLabel* state_;
};

}  // namespace finlab::ui
