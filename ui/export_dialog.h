#pragma once
// Asks where and how large to export the active plot as an image, or which range of its data.
#include <QDialog>

class QCheckBox;
class QLineEdit;
class QSpinBox;
class QRadioButton;

namespace finlab::ui {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    enum class Kind { Image, Data };
    // `plot` is the title of the plot exported, named in the window's title.
    ExportDialog(Kind kind, const QString& plot, const QString& suggested_path, QWidget* parent = nullptr);

    QString path() const;
    QSize imageSize() const;
    bool visibleOnly() const;

private:
    Kind kind_;
    QLineEdit* path_;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QRadioButton* visible_ = nullptr;
};

}  // namespace finlab::ui
