#pragma once
// The paper's fin table from the operator's own sweeps: for each sweep session (one fin each)
// the best regime's mean forward force with its a, b, f, as a table and a bar chart, beside the
// swim-ability note the operator keeps in the session's folder (core/session/fin_note.h). The
// numbers come from core/session/fin_comparison.h (analyseSweep on each journal).
#include <QWidget>
#include <vector>

#include "session/fin_comparison.h"

class QLabel;
class QTableWidget;

namespace finlab::ui {

class DataChartView;

class FinComparisonView : public QWidget {
    Q_OBJECT
public:
    explicit FinComparisonView(QWidget* parent = nullptr);

    // Replaces the compared sessions; false with *error when one is not a usable sweep.
    bool setSessions(const QStringList& dirs, QString* error);
    const std::vector<FinComparisonRow>& rows() const { return rows_; }
    QTableWidget* table() const { return table_; }
    DataChartView* chart() const { return chart_; }
    // Stores the note of row `row` in its session folder (the table's edits call this).
    bool setNote(int row, const FinNote& note, QString* error);

signals:
    void message(const QString& text);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void fillTable();
    void updateChart();
    void noteEdited(int row, int column);

    std::vector<FinComparisonRow> rows_;
    QLabel* hint_;
    QTableWidget* table_;
    DataChartView* chart_;
    bool filling_ = false;
};

}  // namespace finlab::ui
