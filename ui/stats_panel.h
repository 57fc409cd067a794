#pragma once
// Statistics of the active plot's visible window (mean, sd, min, max; Welford via core) and the
// two cursors: each series' value at cursor 1 and 2, the difference, and the time between them.
#include <QWidget>

class QLabel;
class QTableWidget;

namespace finlab::ui {

class ChartView;

class StatsPanel : public QWidget {
    Q_OBJECT
public:
    explicit StatsPanel(QWidget* parent = nullptr);

    void show(ChartView* view);
    QTableWidget* table() const { return table_; }
    QString deltaText() const;

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();

    ChartView* view_ = nullptr;
    QLabel* title_;
    QLabel* delta_;
    QTableWidget* table_;
};

}  // namespace finlab::ui
