#pragma once
// What the sweep found: heatmaps of the mean forward and side force over (a, f) for the chosen
// offset b, the best regime marked, the controllable range outlined (analyseSweep's rule), the
// summary, and the table of every test. Exports the results CSV and the heatmap images.
#include <QWizardPage>

class QComboBox;
class QLabel;
class QTableWidget;

namespace finlab::ui {

class HeatmapView;
class SweepWizard;

class SweepResultsPage : public QWizardPage {
    Q_OBJECT
public:
    explicit SweepResultsPage(SweepWizard* wizard);
    void initializePage() override;

    // Shows the offset b (one of the tested ones).
    void showOffset(double b_deg);
    bool exportResultsCsv(const QString& path, QString* error) const;
    // Writes <base>_forward.<suffix> and <base>_lateral.<suffix> for the offset shown.
    bool exportHeatmaps(const QString& path, QSize size, QString* error) const;

    QComboBox* offsetBox() const { return offset_; }
    HeatmapView* forwardMap() const { return forward_; }
    HeatmapView* lateralMap() const { return lateral_; }
    QTableWidget* table() const { return table_; }
    QLabel* summaryLabel() const { return summary_; }
    // A figure of the results table as shown, by its results.csv column: "forward_N" 4 decimals.
    static QString cellText(const QString& column, double value);
    // The table's column headers, one per column of the results CSV, in the same order.
    static QStringList columnHeaders();

private:
    void exportCsvDialog();
    void exportImagesDialog();

    SweepWizard* wizard_;
    QLabel* summary_;
    QComboBox* offset_;
    HeatmapView* forward_;
    HeatmapView* lateral_;
    QTableWidget* table_;
};

}  // namespace finlab::ui
