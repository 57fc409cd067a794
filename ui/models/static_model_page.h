#pragma once
// The static model of a session: the paper's baskets fitted on a CSV of the session (the sweep's
// results.csv or a samples.csv) by core/identification exactly as `finlab fit --compare` does,
// the comparison table with the recommended basket marked, and for the selected basket the data
// against the model and the residuals. "Save model" writes the comparison JSON into the session.
#include <QWidget>
#include <memory>

#include "identification/static_fit_input.h"
#include "plot/plot_history.h"

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace finlab::ui {

class PlotView;

class StaticModelPage : public QWidget {
    Q_OBJECT
public:
    enum Column { Basket, Rank, Mae, CvMae, CvSe, R2, Aic, CondX, CondXScaled, CondXtX, CondXtXScaled, Mark, ColumnCount };

    explicit StaticModelPage(QWidget* parent = nullptr);

    // The CSV files of `dir` a static fit can use; false when there is none.
    bool setSession(const QString& dir, bool lateral, QString* error);
    void setLateral(bool lateral);
    // Fits the checked baskets on the chosen file; false with *error (shown in the page too).
    bool fit(QString* error);
    bool saveModel(QString* path, QString* error);
    // The column of the chosen file the fit models (forward_N, lateral_cycle_N, ...).
    QString targetColumn() const;

    QComboBox* fileBox() const { return file_box_; }
    QListWidget* basketList() const { return baskets_; }
    QTableWidget* table() const { return table_; }
    PlotView* dataPlot() const { return data_plot_; }
    PlotView* residualPlot() const { return residual_plot_; }
    const BasketComparison& comparison() const { return comparison_; }
    int recommendedRow() const { return comparison_.recommended; }
    QString savedPath() const;

protected:
    void changeEvent(QEvent* e) override;
    // The plots decimate to their width: redraw them once the layout has sized them.
    void resizeEvent(QResizeEvent* e) override;

private:
    void retranslate();
    void updateBasketAvailability();
    std::vector<NamedBasket> availableBaskets() const;
    void fillTable();
    void showBasket(int row);

    QString dir_;
    bool lateral_ = false;
    QComboBox* file_box_;
    QListWidget* baskets_;
    QSpinBox* folds_;
    QPushButton* fit_button_;
    QPushButton* save_button_;
    QLabel* file_label_;
    QLabel* folds_label_;
    QLabel* baskets_label_;
    QLabel* status_;
    QTableWidget* table_;
    PlotView* data_plot_;
    PlotView* residual_plot_;
    std::vector<NamedBasket> fitted_baskets_;
    StaticFitInput input_;
    BasketComparison comparison_;
    PlotHistory history_;
};

}  // namespace finlab::ui
