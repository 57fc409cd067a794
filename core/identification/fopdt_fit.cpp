#include "identification/fopdt_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace finlab {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Residuals offset_r + K z_r(t) - y_r over all records, for parameters (K, ln tau, ln L, offsets).
struct StepResiduals : Eigen::DenseFunctor<double> {
    const std::vector<StepRecord>& records;
    std::size_t total;

    StepResiduals(const std::vector<StepRecord>& r, std::size_t n)
        : DenseFunctor<double>(3 + int(r.size()), int(n)), records(r), total(n) {}

    std::vector<std::vector<double>> responses(double tau, double L) const
    {
        std::vector<std::vector<double>> z;
        for (const StepRecord& r : records)
            z.push_back(fopdtUnitResponse(r.t, r.u, tau, L));
        return z;
    }

    int operator()(const InputType& x, ValueType& f) const
    {
        const auto z = responses(std::exp(x(1)), std::exp(x(2)));
        Eigen::Index i = 0;
        for (std::size_t r = 0; r < records.size(); ++r)
            for (std::size_t k = 0; k < z[r].size(); ++k, ++i)
                f(i) = x(3 + Eigen::Index(r)) + x(0) * z[r][k] - records[r].y[k];
        return 0;
    }

    // Analytic in K and the offsets (the model is linear in them), central differences in the
    // logarithms of tau and L.
    int df(const InputType& x, JacobianType& j) const
    {
        const double h = 1e-5;
        const double tau = std::exp(x(1)), L = std::exp(x(2));
        const auto z = responses(tau, L);
        const auto zt_hi = responses(tau * std::exp(h), L), zt_lo = responses(tau * std::exp(-h), L);
        const auto zl_hi = responses(tau, L * std::exp(h)), zl_lo = responses(tau, L * std::exp(-h));
        j.setZero();
        Eigen::Index i = 0;
        for (std::size_t r = 0; r < records.size(); ++r)
            for (std::size_t k = 0; k < z[r].size(); ++k, ++i) {
                j(i, 0) = z[r][k];
                j(i, 1) = x(0) * (zt_hi[r][k] - zt_lo[r][k]) / (2 * h);
                j(i, 2) = x(0) * (zl_hi[r][k] - zl_lo[r][k]) / (2 * h);
                j(i, 3 + Eigen::Index(r)) = 1.0;
            }
        return 0;
    }
};

double mean(const std::vector<double>& v, std::size_t lo, std::size_t hi)
{
    double s = 0;
    for (std::size_t i = lo; i < hi; ++i) s += v[i];
    return s / double(hi - lo);
}

double medianStep(const std::vector<double>& t)
{
    std::vector<double> d;
    for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
}
}  // namespace

std::vector<StepEdge> findSteps(const StepRecord& r, QString* why)
{
    std::vector<StepEdge> edges;
    if (r.u.size() < 2) {
        *why = QStringLiteral("%1: fewer than two samples").arg(r.source);
        return edges;
    }
    const auto [lo, hi] = std::minmax_element(r.u.begin(), r.u.end());
    const double range = *hi - *lo;
    double largest = 0.0;
    for (std::size_t i = 1; i < r.u.size(); ++i)
        largest = std::max(largest, std::abs(r.u[i] - r.u[i - 1]));
    // A step is a jump of at least a quarter of the range (a ramp has none); with that, every jump
    // above half the largest counts, so a staircase 0 -> 20 -> 40 gives two steps.
    if (range > 0 && largest >= 0.25 * range)
        for (std::size_t i = 1; i < r.u.size(); ++i)
            if (std::abs(r.u[i] - r.u[i - 1]) > 0.5 * largest)
                edges.push_back({i, r.u[i - 1], r.u[i]});
    if (edges.empty())
        *why = range > 0 ? QStringLiteral("%1: the input never steps: its largest change between two samples is %2, "
                                          "less than a quarter of its range %3")
                               .arg(r.source).arg(largest).arg(range)
                         : QStringLiteral("%1: the input never steps: it is constant at %2").arg(r.source).arg(*lo);
    return edges;
}

FopdtModel twoPointEstimate(const StepRecord& r, const StepEdge& edge, std::size_t window_end)
{
    const std::size_t i0 = edge.index;
    const double h = medianStep(r.t);
    // Level before: the last quarter of what precedes the step; after: the last fifth of the window.
    const std::size_t pre_lo = i0 - std::max<std::size_t>(1, i0 / 4);
    const double y0 = mean(r.y, pre_lo, i0);
    const std::size_t post = window_end - i0;
    const double y1 = mean(r.y, window_end - std::max<std::size_t>(1, post / 5), window_end);
    const double t_step = 0.5 * (r.t[i0 - 1] + r.t[i0]);
    auto crossing = [&](double share) {
        for (std::size_t i = i0; i < window_end; ++i) {
            const double s = (r.y[i] - y0) / (y1 - y0);
            if (s >= share) {
                const double sp = (r.y[i - 1] - y0) / (y1 - y0);
                const double f = s > sp ? (share - sp) / (s - sp) : 1.0;
                return r.t[i - 1] + std::clamp(f, 0.0, 1.0) * (r.t[i] - r.t[i - 1]) - t_step;
            }
        }
        return kNaN;
    };
    const double t28 = crossing(0.283), t63 = crossing(0.632);
    FopdtModel m;
    m.K = (y1 - y0) / (edge.u_after - edge.u_before);
    m.tau_s = 1.5 * (t63 - t28);
    m.L_s = t63 - m.tau_s;
    if (!std::isfinite(m.tau_s)) {
        m.tau_s = (r.t[window_end - 1] - t_step) / 5.0;
        m.L_s = h;
    }
    m.tau_s = std::max(m.tau_s, h / 2);
    m.L_s = std::max(m.L_s, h / 4);
    m.K_se = m.tau_se = m.L_se = kNaN;
    return m;
}

bool fitFopdt(const std::vector<StepRecord>& records, const FopdtFitOptions& options, FopdtFitResult* out,
              QString* error)
{
    if (records.empty()) {
        *error = QStringLiteral("no step record to fit");
        return false;
    }
    FopdtFitResult res;
    std::vector<std::vector<StepEdge>> edges;
    for (const StepRecord& r : records) {
        edges.push_back(findSteps(r, error));
        if (edges.back().empty())
            return false;
        const StepEdge& first = edges.back().front();
        const std::size_t end = edges.back().size() > 1 ? edges.back()[1].index : r.t.size();
        if (first.index < 2 || end - first.index < 5) {
            *error = QStringLiteral("%1: too few rows around the step at t = %2 (%3 before, %4 after; needs 2 and 5)")
                         .arg(r.source).arg(r.t[first.index]).arg(first.index).arg(end - first.index);
            return false;
        }
        // A flat output has no response to fit: the fit would be a gain of zero "explaining" it.
        const auto [y_lo, y_hi] = std::minmax_element(r.y.begin(), r.y.end());
        if (!(*y_hi > *y_lo)) {
            *error = QStringLiteral("%1: the output does not respond to the steps: it is constant at %2").arg(r.source).arg(*y_lo);
            return false;
        }
        res.steps += edges.back().size();
        res.samples += r.t.size();
    }
    const StepRecord& r0 = records.front();
    res.start = twoPointEstimate(r0, edges[0][0], edges[0].size() > 1 ? edges[0][1].index : r0.t.size());

    StepResiduals functor(records, res.samples);
    Eigen::VectorXd x(3 + Eigen::Index(records.size()));
    x(0) = res.start.K;
    x(1) = std::log(res.start.tau_s);
    x(2) = std::log(res.start.L_s);
    for (std::size_t r = 0; r < records.size(); ++r)
        x(3 + Eigen::Index(r)) = mean(records[r].y, 0, edges[r][0].index);  // at rest z = 0: y before the step
    Eigen::LevenbergMarquardt<StepResiduals> lm(functor);
    lm.setMaxfev(options.max_function_evaluations);
    lm.setXtol(1e-12);
    lm.setFtol(1e-12);
    lm.minimize(x);
    res.evaluations = int(lm.nfev());

    FopdtModel& m = res.model;
    m.K = x(0);
    m.tau_s = std::exp(x(1));
    m.L_s = std::exp(x(2));
    if (!std::isfinite(m.K) || !std::isfinite(m.tau_s) || !std::isfinite(m.L_s)) {
        *error = QStringLiteral("%1: the fit did not converge (K %2, tau %3 s, L %4 s from the start K %5, tau %6 s, L %7 s)")
                     .arg(r0.source).arg(m.K).arg(m.tau_s).arg(m.L_s).arg(res.start.K).arg(res.start.tau_s).arg(res.start.L_s);
        return false;
    }
    Eigen::VectorXd f(functor.values());
    functor(x, f);
    Eigen::MatrixXd j(functor.values(), functor.inputs());
    functor.df(x, j);
    // To the natural parameters: d/dtau = d/dln(tau) / tau.
    j.col(1) /= m.tau_s;
    j.col(2) /= m.L_s;
    const double n = double(res.samples), p = double(x.size());
    const double s2 = f.squaredNorm() / (n - p);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    Eigen::VectorXd inv2 = Eigen::VectorXd::Zero(sv.size());
    Eigen::VectorXd unidentified = Eigen::VectorXd::Zero(sv.size());
    for (Eigen::Index k = 0; k < sv.size(); ++k) {
        if (sv(k) > sv(0) * 1e-10)
            inv2(k) = 1.0 / (sv(k) * sv(k));
        else  // a direction the data does not determine (e.g. L pressed to 0): no finite error
            unidentified += svd.matrixV().col(k).cwiseAbs2();
    }
    const Eigen::MatrixXd cov = s2 * svd.matrixV() * inv2.asDiagonal() * svd.matrixV().transpose();
    auto se = [&](int i) { return unidentified(i) > 1e-6 ? kNaN : std::sqrt(cov(i, i)); };
    m.K_se = se(0);
    m.tau_se = se(1);
    m.L_se = se(2);

    double ss_dev = 0.0;
    Eigen::Index i = 0;
    double lag_num = 0.0;
    for (std::size_t r = 0; r < records.size(); ++r) {
        const double ym = mean(records[r].y, 0, records[r].y.size());
        res.offsets.push_back(x(3 + Eigen::Index(r)));
        std::vector<double> fit, resid;
        for (std::size_t k = 0; k < records[r].y.size(); ++k, ++i) {
            resid.push_back(-f(i));
            fit.push_back(records[r].y[k] + f(i));
            ss_dev += (records[r].y[k] - ym) * (records[r].y[k] - ym);
            if (k > 0)
                lag_num += resid[k] * resid[k - 1];
        }
        res.fitted.push_back(fit);
        res.residuals.push_back(resid);
    }
    m.fit_percent = 100.0 * (1.0 - std::sqrt(f.squaredNorm() / ss_dev));
    res.rmse = std::sqrt(f.squaredNorm() / n);
    res.residual_lag1 = f.squaredNorm() > 0 ? lag_num / f.squaredNorm() : 0.0;
    *out = res;
    return true;
}

}  // namespace finlab
