#include "export_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>

namespace finlab::ui {

ExportDialog::ExportDialog(Kind kind, const QString& plot, const QString& suggested_path, QWidget* parent)
    : QDialog(parent), kind_(kind)
{
    setWindowTitle((kind == Kind::Image ? tr("Export plot image") : tr("Export plot data")) + QStringLiteral(": ") + plot);
    path_ = new QLineEdit(suggested_path, this);
    path_->setMinimumWidth(path_->fontMetrics().averageCharWidth() * 60);  // a whole path in sight
    path_->setToolTip(kind == Kind::Image ? tr("File to write: .png, .svg or .pdf") : tr("CSV file to write"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    browse->setToolTip(tr("Choose the file"));
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString filter = kind_ == Kind::Image ? tr("Images (*.png *.svg *.pdf)") : tr("CSV files (*.csv)");
        const QString p = QFileDialog::getSaveFileName(this, windowTitle(), path_->text(), filter);
        if (!p.isEmpty())
            path_->setText(p);
    });
    auto* path_row = new QHBoxLayout;
    path_row->addWidget(path_, 1);
    path_row->addWidget(browse);
    auto* form = new QFormLayout(this);
    form->addRow(tr("File:"), path_row);
    if (kind == Kind::Image) {
        width_ = new QSpinBox(this);
        height_ = new QSpinBox(this);
        for (QSpinBox* s : {width_, height_}) {
            s->setRange(16, 20000);
            s->setSuffix(tr(" px"));
        }
        width_->setValue(1600);
        height_->setValue(900);
        width_->setToolTip(tr("Width of the image (points for PDF)"));
        height_->setToolTip(tr("Height of the image (points for PDF)"));
        form->addRow(tr("Width:"), width_);
        form->addRow(tr("Height:"), height_);
    } else {
        visible_ = new QRadioButton(tr("Visible range"), this);
        auto* all = new QRadioButton(tr("Whole history"), this);
        visible_->setChecked(true);
        visible_->setToolTip(tr("Only the rows inside the plot's time axis"));
        all->setToolTip(tr("Every row the plot holds"));
        form->addRow(tr("Rows:"), visible_);
        form->addRow(QString(), all);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

QString ExportDialog::path() const { return path_->text(); }
QSize ExportDialog::imageSize() const { return width_ ? QSize(width_->value(), height_->value()) : QSize(); }
bool ExportDialog::visibleOnly() const { return !visible_ || visible_->isChecked(); }

}  // namespace finlab::ui
