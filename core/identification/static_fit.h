#pragma once
// Least squares for the static model (LabPlot-style: the fit's inputs and results are plain
// values). Regressors are centred and scaled to unit standard deviation and solved by
// column-pivoting Householder QR; the normal equations are never formed. Coefficients and
// standard errors are mapped back to the original units.
#include <QJsonObject>
#include <QString>
#include <vector>

#include "identification/regressor_terms.h"
#include "identification/static_model.h"

namespace finlab {

struct StaticFitData {
    InputSeries inputs;     // a, b and their derivatives, one row per usable sample
    std::vector<double> y;  // the target column on the same rows
};

struct StaticFitOptions {
    QString target;
    std::vector<RegressorTerm> terms;  // without the intercept
    int cv_folds = 5;                  // contiguous blocks: the rows are a time series
    // A scaled column whose QR pivot is below this fraction of the largest is dependent.
    double rank_tolerance = 1e-9;
};

struct StaticFitResult {
    StaticModel model;
    double intercept_se = 0.0;
    std::vector<double> std_errors;  // one per term, NaN for a dependent term
    std::size_t rows = 0;
    int columns = 0;  // terms + intercept
    int rank = 0;
    double target_range = 0.0;   // max - min of the target: the MAE's 100 %
    double mae_percent = 0.0;    // mean |residual| in percent of target_range
    double rmse = 0.0;
    double r2 = 0.0;
    double aic = 0.0, bic = 0.0;  // n ln(SSE/n) + 2k, + k ln n; k = rank
    int cv_folds = 0;
    double cv_mae_percent = 0.0;  // held-out MAE over all folds, percent of target_range
    double cv_mae_se = 0.0;       // standard error of the per-fold MAEs
    // Singular-value condition numbers of X = [1, terms]: raw, and with the terms centred and
    // scaled. cond(X^T X) = cond(X)^2. Infinite when X is singular.
    double cond_x = 0.0, cond_x_scaled = 0.0, cond_xtx = 0.0, cond_xtx_scaled = 0.0;
    std::vector<double> residuals;

    bool rankDeficient() const { return rank < columns; }
    // The keys of `finlab fit --json` ("kind": "static"), the model's included.
    QJsonObject toJson() const;
};

// Rows needed to fit `terms` with `folds`-fold cross-validation.
std::size_t minimumRows(std::size_t terms, int folds);

// Fits. Fails (false, *error) only when there are too few rows for the basket; a rank-deficient
// basket is fitted on its independent terms and reported (rank, dependent_terms).
bool fitStaticModel(const StaticFitData& data, const StaticFitOptions& options, StaticFitResult* result,
                    QString* error);

// The paper's baskets (PAPER-TARGETS item 9), each the previous plus two terms.
struct NamedBasket {
    QString name;  // "{a, b}", "+ {da, db}", ...
    std::vector<RegressorTerm> terms;
};
std::vector<NamedBasket> paperBaskets();

struct BasketComparison {
    std::vector<NamedBasket> baskets;
    std::vector<StaticFitResult> fits;
    int lowest_cv = -1;   // the basket with the lowest cross-validated MAE
    int recommended = -1; // the smallest basket within one standard error of the lowest CV MAE
    QJsonObject toJson() const;
};

bool compareBaskets(const StaticFitData& data, const QString& target, const std::vector<NamedBasket>& baskets,
                    int cv_folds, BasketComparison* out, QString* error);

}  // namespace finlab
