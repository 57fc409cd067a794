#pragma once
// Analysis > Models…: the fitted models of one session folder (as `finlab sweep`, `finlab
// modulate` or `finlab step` write them): the static basket comparison of `finlab fit` and the
// FOPDT of `finlab fit-step`, for the forward or the lateral force. Each page fits with the same
// core functions the commands use and saves the same JSON into the session.
#include <QWidget>

#include "identification/fopdt_model.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTabWidget;

namespace finlab::ui {

class StaticModelPage;
class StepModelPage;

class ModelView : public QWidget {
    Q_OBJECT
public:
    explicit ModelView(QWidget* parent = nullptr);

    // Loads `dir` and fits what it holds (the static baskets on its results.csv or samples.csv,
    // the FOPDT when its samples have a step). False with *error when the folder has nothing to fit.
    bool openSession(const QString& dir, QString* error);
    // 0: forward force, 1: lateral; refits.
    void setTarget(int target);
    const QString& sessionDir() const { return dir_; }

    StaticModelPage* staticPage() const { return static_page_; }
    StepModelPage* stepPage() const { return step_page_; }
    QTabWidget* tabs() const { return tabs_; }

signals:
    void tuneRequested(const finlab::FopdtModel& model);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void refit();
    void chooseSession();

    QString dir_;
    QLabel* session_label_;
    QLabel* target_label_;
    QComboBox* target_box_;
    QPushButton* open_button_;
    QTabWidget* tabs_;
    StaticModelPage* static_page_;
    StepModelPage* step_page_;
};

}  // namespace finlab::ui
