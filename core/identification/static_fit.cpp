#include "identification/static_fit.h"

#include <Eigen/Dense>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <limits>

namespace finlab {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

// One least-squares solve on a subset of rows, on centred and scaled columns.
struct Solve {
    std::vector<int> kept;        // indices of the independent terms
    std::vector<int> dependent;   // indices of the terms the data cannot tell from the others
    Eigen::VectorXd theta;        // [intercept, coefficient of each kept term], original units
    Eigen::MatrixXd unscaled_inv; // (X_kept^T X_kept)^-1 in original units, X_kept = [1, kept terms]
};

Eigen::MatrixXd termMatrix(const InputSeries& in, const std::vector<RegressorTerm>& terms)
{
    Eigen::MatrixXd x(in.rows(), terms.size());
    for (std::size_t i = 0; i < in.rows(); ++i) {
        const InputDerivatives v = in.at(i);
        for (std::size_t j = 0; j < terms.size(); ++j)
            x(i, j) = terms[j].value(v);
    }
    return x;
}

// [1, (x - mean) / sd] with the centring and scaling used; a constant column becomes zeros (it
// carries nothing the intercept does not).
Eigen::MatrixXd scaled(const Eigen::MatrixXd& x, Eigen::VectorXd* mean, Eigen::VectorXd* sd)
{
    const Eigen::Index n = x.rows(), p = x.cols();
    *mean = x.colwise().mean().transpose();
    *sd = Eigen::VectorXd(p);
    Eigen::MatrixXd z(n, p + 1);
    z.col(0).setOnes();
    for (Eigen::Index j = 0; j < p; ++j) {
        const Eigen::VectorXd c = x.col(j).array() - (*mean)(j);
        const double s = std::sqrt(c.squaredNorm() / double(n));
        const bool constant = !(s > 1e-13 * std::max(std::abs((*mean)(j)), x.col(j).cwiseAbs().maxCoeff()));
        (*sd)(j) = constant ? 0.0 : s;
        z.col(j + 1) = constant ? Eigen::VectorXd::Zero(n) : Eigen::VectorXd(c / s);
    }
    return z;
}

// With `forced_kept` empty the independent terms are found by the pivoted QR; otherwise those
// terms are used (cross-validation keeps the full fit's choice).
Solve solve(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double tolerance, const std::vector<int>* forced_kept)
{
    Eigen::VectorXd mean, sd;
    const Eigen::MatrixXd z = scaled(x, &mean, &sd);
    Solve s;
    if (forced_kept) {
        s.kept = *forced_kept;
    } else {
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(z);
        qr.setThreshold(tolerance);
        const auto& perm = qr.colsPermutation().indices();
        for (Eigen::Index k = 0; k < perm.size(); ++k) {
            const int col = perm(k);
            if (col == 0)
                continue;  // the intercept: orthogonal to the centred columns, never dependent
            (k < qr.rank() ? s.kept : s.dependent).push_back(col - 1);
        }
        std::sort(s.kept.begin(), s.kept.end());
        std::sort(s.dependent.begin(), s.dependent.end());
    }
    const Eigen::Index r = Eigen::Index(s.kept.size()) + 1;
    Eigen::MatrixXd zr(z.rows(), r);
    zr.col(0) = z.col(0);
    for (Eigen::Index k = 1; k < r; ++k)
        zr.col(k) = z.col(s.kept[k - 1] + 1);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(zr);
    qr.setThreshold(tolerance);
    const Eigen::VectorXd gamma = qr.solve(y);

    // theta = T gamma: coefficient = gamma / sd, intercept = gamma_0 - sum gamma_j mean_j / sd_j.
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(r, r);
    T(0, 0) = 1.0;
    for (Eigen::Index k = 1; k < r; ++k) {
        const int j = s.kept[k - 1];
        const double inv = sd(j) > 0 ? 1.0 / sd(j) : 0.0;
        T(k, k) = inv;
        T(0, k) = -mean(j) * inv;
    }
    s.theta = T * gamma;
    // (Zr^T Zr)^-1 = P R^-1 R^-T P^T from the QR, never from forming Zr^T Zr.
    const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(r, r).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(r, r));
    const Eigen::MatrixXd P = qr.colsPermutation();
    const Eigen::MatrixXd zinv = P * Rinv * Rinv.transpose() * P.transpose();
    s.unscaled_inv = T * zinv * T.transpose();
    return s;
}

Eigen::VectorXd predict(const Eigen::MatrixXd& x, const Solve& s)
{
    Eigen::VectorXd y = Eigen::VectorXd::Constant(x.rows(), s.theta(0));
    for (std::size_t k = 0; k < s.kept.size(); ++k)
        y += s.theta(Eigen::Index(k) + 1) * x.col(s.kept[k]);
    return y;
}

double conditionNumber(const Eigen::MatrixXd& m)
{
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
    const double smin = sv(sv.size() - 1);
    return smin > 0 ? sv(0) / smin : std::numeric_limits<double>::infinity();
}

Eigen::MatrixXd rowsOf(const Eigen::MatrixXd& m, const std::vector<Eigen::Index>& rows)
{
    Eigen::MatrixXd out(Eigen::Index(rows.size()), m.cols());
    for (std::size_t i = 0; i < rows.size(); ++i)
        out.row(Eigen::Index(i)) = m.row(rows[i]);
    return out;
}
}  // namespace

std::size_t minimumRows(std::size_t terms, int folds)
{
    return std::max<std::size_t>(2 * (terms + 1), 2 * std::size_t(std::max(folds, 1)));
}

bool fitStaticModel(const StaticFitData& data, const StaticFitOptions& options, StaticFitResult* result, QString* error)
{
    const std::size_t n = data.y.size(), p = options.terms.size();
    const std::size_t needed = minimumRows(p, options.cv_folds);
    if (n < needed) {
        *error = QStringLiteral("%1 usable rows; the basket (%2 coefficients, %3-fold cross-validation) needs at least %4")
                     .arg(n).arg(p + 1).arg(options.cv_folds).arg(needed);
        return false;
    }
    const Eigen::Map<const Eigen::VectorXd> y(data.y.data(), Eigen::Index(n));
    const double range = y.maxCoeff() - y.minCoeff();
    if (!(range > 0)) {
        *error = QStringLiteral("the target column '%1' is constant over the %2 usable rows").arg(options.target).arg(n);
        return false;
    }
    const Eigen::MatrixXd x = termMatrix(data.inputs, options.terms);
    const Solve s = solve(x, y, options.rank_tolerance, nullptr);

    StaticFitResult r;
    r.rows = n;
    r.columns = int(p) + 1;
    r.rank = int(s.kept.size()) + 1;
    r.target_range = range;
    StaticModel& m = r.model;
    m.target = options.target;
    m.terms = options.terms;
    m.intercept = s.theta(0);
    m.coefficients.assign(p, 0.0);
    r.std_errors.assign(p, kNaN);
    const Eigen::VectorXd res = y - predict(x, s);
    const double sse = res.squaredNorm();
    const double dof = double(n) - double(r.rank);
    const double s2 = sse / dof;
    r.intercept_se = std::sqrt(s2 * s.unscaled_inv(0, 0));
    for (std::size_t k = 0; k < s.kept.size(); ++k) {
        m.coefficients[s.kept[k]] = s.theta(Eigen::Index(k) + 1);
        r.std_errors[s.kept[k]] = std::sqrt(s2 * s.unscaled_inv(Eigen::Index(k) + 1, Eigen::Index(k) + 1));
    }
    for (int j : s.dependent)
        m.dependent_terms << options.terms[j].name;
    const auto& a = data.inputs.v[0][0];
    const auto& b = data.inputs.v[1][0];
    m.a_min = *std::min_element(a.begin(), a.end());
    m.a_max = *std::max_element(a.begin(), a.end());
    m.b_min = *std::min_element(b.begin(), b.end());
    m.b_max = *std::max_element(b.begin(), b.end());

    r.residuals.assign(res.data(), res.data() + n);
    r.mae_percent = 100.0 * res.cwiseAbs().mean() / range;
    r.rmse = std::sqrt(sse / double(n));
    r.r2 = 1.0 - sse / (y.array() - y.mean()).square().sum();
    const double log_mse = std::log(sse / double(n));
    r.aic = double(n) * log_mse + 2.0 * r.rank;
    r.bic = double(n) * log_mse + r.rank * std::log(double(n));

    Eigen::MatrixXd x1(x.rows(), x.cols() + 1);
    x1.col(0).setOnes();
    x1.rightCols(x.cols()) = x;
    Eigen::VectorXd mean, sd;
    r.cond_x = conditionNumber(x1);
    r.cond_x_scaled = conditionNumber(scaled(x, &mean, &sd));
    r.cond_xtx = r.cond_x * r.cond_x;
    r.cond_xtx_scaled = r.cond_x_scaled * r.cond_x_scaled;

    // Contiguous folds: shuffled folds would let each held-out sample be predicted from its own
    // neighbours in time, which says nothing about a new run.
    r.cv_folds = options.cv_folds;
    double abs_sum = 0.0;
    std::vector<double> fold_mae;
    for (int f = 0; f < options.cv_folds; ++f) {
        const std::size_t lo = f * n / options.cv_folds, hi = (f + 1) * n / options.cv_folds;
        std::vector<Eigen::Index> train, test;
        for (std::size_t i = 0; i < n; ++i)
            ((i >= lo && i < hi) ? test : train).push_back(Eigen::Index(i));
        const Eigen::MatrixXd xt = rowsOf(x, train);
        Eigen::VectorXd yt(Eigen::Index(train.size()));
        for (std::size_t i = 0; i < train.size(); ++i)
            yt(Eigen::Index(i)) = y(train[i]);
        const Solve sf = solve(xt, yt, options.rank_tolerance, &s.kept);
        const Eigen::MatrixXd xh = rowsOf(x, test);
        const Eigen::VectorXd yh = predict(xh, sf);
        double fold_sum = 0.0;
        for (std::size_t i = 0; i < test.size(); ++i)
            fold_sum += std::abs(y(test[i]) - yh(Eigen::Index(i)));
        abs_sum += fold_sum;
        fold_mae.push_back(100.0 * fold_sum / double(test.size()) / range);
    }
    r.cv_mae_percent = 100.0 * abs_sum / double(n) / range;
    double mf = 0, vf = 0;
    for (double v : fold_mae) mf += v / fold_mae.size();
    for (double v : fold_mae) vf += (v - mf) * (v - mf) / (fold_mae.size() - 1);
    r.cv_mae_se = std::sqrt(vf / fold_mae.size());
    *result = r;
    return true;
}

QJsonObject StaticFitResult::toJson() const
{
    QJsonObject o;
    o["kind"] = "static";
    model.writeJson(&o);
    QJsonObject se;
    se["1"] = number(intercept_se);
    for (std::size_t j = 0; j < model.terms.size(); ++j)
        se[model.terms[j].name] = number(std_errors[j]);
    o["std_errors"] = se;
    o["rows"] = double(rows);
    o["columns"] = columns;
    o["rank"] = rank;
    o["rank_deficient"] = rankDeficient();
    o["target_range"] = target_range;
    o["mae_percent"] = number(mae_percent);
    o["mae_percent_of"] = "the target's range (max - min over the fitted rows)";
    o["rmse"] = number(rmse);
    o["r2"] = number(r2);
    o["aic"] = number(aic);
    o["bic"] = number(bic);
    o["cv_folds"] = cv_folds;
    o["cv_mae_percent"] = number(cv_mae_percent);
    o["cv_mae_se"] = number(cv_mae_se);
    o["cond_x"] = number(cond_x);
    o["cond_x_scaled"] = number(cond_x_scaled);
    o["cond_xtx"] = number(cond_xtx);
    o["cond_xtx_scaled"] = number(cond_xtx_scaled);
    o["derivatives"] = "central three-point differences on the time column, unsmoothed";
    return o;
}

std::vector<NamedBasket> paperBaskets()
{
    const QStringList added = {"a,b", "da,db", "dda,ddb", "a2,b2", "a3,b3", "a4,b4"};
    std::vector<NamedBasket> out;
    std::vector<RegressorTerm> terms;
    for (int i = 0; i < added.size(); ++i) {
        std::vector<RegressorTerm> more;
        QString ignored;
        parseBasket(added[i], &more, &ignored);
        terms.insert(terms.end(), more.begin(), more.end());
        const QString set = "{" + QString(added[i]).replace(",", ", ") + "}";
        out.push_back({i == 0 ? set : "+ " + set, terms});
    }
    return out;
}

bool compareBaskets(const StaticFitData& data, const QString& target, const std::vector<NamedBasket>& baskets,
                    int cv_folds, BasketComparison* out, QString* error)
{
    BasketComparison c;
    c.baskets = baskets;
    for (const NamedBasket& b : baskets) {
        StaticFitOptions o;
        o.target = target;
        o.terms = b.terms;
        o.cv_folds = cv_folds;
        StaticFitResult r;
        if (!fitStaticModel(data, o, &r, error)) {
            *error = QStringLiteral("basket %1: %2").arg(b.name, *error);
            return false;
        }
        c.fits.push_back(r);
    }
    for (std::size_t i = 0; i < c.fits.size(); ++i)
        if (c.lowest_cv < 0 || c.fits[i].cv_mae_percent < c.fits[c.lowest_cv].cv_mae_percent)
            c.lowest_cv = int(i);
    // One-standard-error rule: a bigger basket has to beat the smaller ones by more than the
    // spread of its own held-out error to be worth its terms.
    const double bar = c.fits[c.lowest_cv].cv_mae_percent + c.fits[c.lowest_cv].cv_mae_se;
    for (std::size_t i = 0; i < c.fits.size(); ++i)
        if (c.fits[i].cv_mae_percent <= bar) {
            c.recommended = int(i);
            break;
        }
    *out = c;
    return true;
}

QJsonObject BasketComparison::toJson() const
{
    QJsonObject o;
    o["kind"] = "static_comparison";
    QJsonArray all;
    for (std::size_t i = 0; i < fits.size(); ++i) {
        QJsonObject f = fits[i].toJson();
        f["basket"] = baskets[i].name;
        all.append(f);
    }
    o["target"] = fits.empty() ? QString() : fits.front().model.target;
    o["baskets"] = all;
    if (recommended >= 0) {
        o["lowest_cv_basket"] = baskets[lowest_cv].name;
        o["recommended_basket"] = baskets[recommended].name;
        o["recommended_by"] =
            "the smallest basket whose cross-validated MAE is within one standard error of the lowest";
        o["recommended"] = all[recommended];
    }
    return o;
}

}  // namespace finlab
