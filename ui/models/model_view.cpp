#include "models/model_view.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "models/static_model_page.h"
#include "models/step_model_page.h"

namespace finlab::ui {

ModelView::ModelView(QWidget* parent) : QWidget(parent)
{
    setObjectName("modelView");
    session_label_ = new QLabel(this);
    session_label_->setObjectName("modelSession");
    target_label_ = new QLabel(this);
    target_box_ = new QComboBox(this);
    target_box_->setObjectName("modelTarget");
    target_box_->addItems({QString(), QString()});
    open_button_ = new QPushButton(this);
    open_button_->setObjectName("openModelSession");
    tabs_ = new QTabWidget(this);
    static_page_ = new StaticModelPage(this);
    step_page_ = new StepModelPage(this);
    tabs_->addTab(static_page_, QString());
    tabs_->addTab(step_page_, QString());

    auto* top = new QHBoxLayout;
    top->addWidget(open_button_);
    top->addWidget(session_label_, 1);
    top->addWidget(target_label_);
    top->addWidget(target_box_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(tabs_, 1);

    connect(open_button_, &QPushButton::clicked, this, [this] { chooseSession(); });
    connect(target_box_, &QComboBox::activated, this, [this](int i) { setTarget(i); });
    connect(step_page_, &StepModelPage::tuneRequested, this, &ModelView::tuneRequested);
    retranslate();
}

bool ModelView::openSession(const QString& dir, QString* error)
{
    if (!QFileInfo(dir).isDir()) {
        *error = tr("%1: not a folder").arg(QDir::toNativeSeparators(dir));
        return false;
    }
    dir_ = QDir(dir).absolutePath();
    session_label_->setText(QDir::toNativeSeparators(dir_));
    const bool lateral = target_box_->currentIndex() == 1;
    QString static_error, step_error;
    const bool has_static = static_page_->setSession(dir_, lateral, &static_error);
    const bool has_step = step_page_->setSession(dir_, lateral, &step_error);
    if (!has_static && !has_step) {
        *error = static_error;
        return false;
    }
    refit();
    return true;
}

void ModelView::setTarget(int target)
{
    target_box_->setCurrentIndex(target);
    static_page_->setLateral(target == 1);
    step_page_->setLateral(target == 1);
    if (!dir_.isEmpty())
        refit();
}

void ModelView::refit()
{
    QApplication::setOverrideCursor(Qt::WaitCursor);
    QString e;
    const bool static_ok = static_page_->fit(&e);
    // A session without a step (a sweep, a modulated sweep) has no dynamic model: the page says so.
    const bool step_ok = step_page_->fit(&e);
    QApplication::restoreOverrideCursor();
    // A sweep (results.csv) is about the static map; a step session's samples about the dynamics.
    const bool sweep = QFileInfo::exists(QDir(dir_).filePath("results.csv"));
    tabs_->setCurrentWidget(step_ok && !(sweep && static_ok) ? static_cast<QWidget*>(step_page_) : static_page_);
}

void ModelView::chooseSession()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a session folder"), dir_);
    if (dir.isEmpty())
        return;
    QString e;
    if (!openSession(dir, &e))
        session_label_->setText(e);
}

void ModelView::changeEvent(QEvent* e)
{
    QWidget::changeEvent(e);
    if (e->type() == QEvent::LanguageChange)
        retranslate();
}

void ModelView::retranslate()
{
    open_button_->setText(tr("Open session…"));
    if (dir_.isEmpty())
        session_label_->setText(tr("No session: open a folder written by finlab sweep, modulate or step"));
    target_label_->setText(tr("Target"));
    target_box_->setItemText(0, tr("forward force"));
    target_box_->setItemText(1, tr("lateral force"));
    tabs_->setTabText(0, tr("Static model (baskets)"));
    tabs_->setTabText(1, tr("Step response (FOPDT)"));
    open_button_->setToolTip(tr("Choose a session folder: a sweep (results.csv) or a step test or modulated run (samples.csv)"));
    target_box_->setToolTip(tr("The force the models describe: forward (thrust) or lateral (side) force"));
    for (QWidget* b : tabs_->tabBar()->findChildren<QToolButton*>())
        b->setToolTip(tr("Show more tabs"));
}

}  // namespace finlab::ui
