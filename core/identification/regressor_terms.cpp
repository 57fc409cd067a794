#include "identification/regressor_terms.h"

#include <QRegularExpression>
#include <cmath>

namespace finlab {

namespace {
const char* const kSignalNames[2] = {"a", "b"};

QString factorName(const RegressorFactor& f)
{
    QString s = QString(f.derivative, QLatin1Char('d')) + kSignalNames[f.signal];
    if (f.power != 1)
        s += QString::number(f.power);
    return s;
}
}  // namespace

double RegressorTerm::value(const InputDerivatives& v) const
{
    double product = 1.0;
    for (const RegressorFactor& f : factors)
        product *= std::pow(v[f.signal][f.derivative], f.power);
    return product;
}

bool RegressorTerm::usesDerivatives() const
{
    for (const RegressorFactor& f : factors)
        if (f.derivative > 0)
            return true;
    return false;
}

bool parseRegressorTerm(const QString& text, RegressorTerm* out, QString* error)
{
    const QString term = text.trimmed();
    RegressorTerm t;
    if (term == QLatin1String("1")) {
        t.name = term;
        *out = t;
        return true;
    }
    // One factor: optional d or dd, the signal, an optional power (a2, a^2).
    static const QRegularExpression factor_re(QStringLiteral("^(d{0,2})([ab])(?:\\^?([1-9]))?$"));
    QStringList names;
    for (const QString& part : term.split(QLatin1Char('*'))) {
        const auto m = factor_re.match(part.trimmed());
        if (!m.hasMatch()) {
            *error = QStringLiteral("term '%1': '%2' is not a, b, da, dda, db or ddb with an optional power 1..9 "
                                    "(e.g. a2, db, a*b)")
                         .arg(term, part.trimmed());
            return false;
        }
        RegressorFactor f;
        f.derivative = int(m.captured(1).size());
        f.signal = m.captured(2) == QLatin1String("a") ? 0 : 1;
        f.power = m.captured(3).isEmpty() ? 1 : m.captured(3).toInt();
        t.factors.push_back(f);
        names << factorName(f);
    }
    t.name = names.join(QLatin1Char('*'));
    *out = t;
    return true;
}

bool parseBasket(const QString& text, std::vector<RegressorTerm>* out, QString* error)
{
    std::vector<RegressorTerm> terms;
    QStringList seen;
    for (const QString& part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        RegressorTerm t;
        if (!parseRegressorTerm(part, &t, error))
            return false;
        if (t.isIntercept())
            continue;  // always in the model
        if (seen.contains(t.name)) {
            *error = QStringLiteral("term '%1' is in the basket twice").arg(t.name);
            return false;
        }
        seen << t.name;
        terms.push_back(t);
    }
    if (terms.empty()) {
        *error = QStringLiteral("the basket has no term besides the intercept");
        return false;
    }
    *out = terms;
    return true;
}

QStringList termNames(const std::vector<RegressorTerm>& terms)
{
    QStringList names;
    for (const RegressorTerm& t : terms)
        names << t.name;
    return names;
}

void differentiate(const std::vector<double>& t, const std::vector<double>& x, std::vector<double>* dx,
                   std::vector<double>* ddx)
{
    const std::size_t n = t.size();
    dx->assign(n, 0.0);
    ddx->assign(n, 0.0);
    if (n < 3)
        return;
    // Three-point Lagrange differentiation at the middle point (i) of (i-1, i, i+1), or at an end
    // point of the first / last three, for uneven steps h1, h2.
    auto stencil = [&](std::size_t c, std::size_t at, double* d1, double* d2) {
        const double t0 = t[c - 1], t1 = t[c], t2 = t[c + 1];
        const double x0 = x[c - 1], x1 = x[c], x2 = x[c + 1];
        const double s = t[at];
        const double l0 = ((s - t1) + (s - t2)) / ((t0 - t1) * (t0 - t2));
        const double l2 = ((s - t0) + (s - t1)) / ((t2 - t0) * (t2 - t1));
        // The weights sum to zero; written on differences so that a constant gives exactly 0
        // (a held b must come out as a zero column, not as rounding noise).
        *d1 = l0 * (x0 - x1) + l2 * (x2 - x1);
        *d2 = 2.0 * ((x0 - x1) / ((t0 - t1) * (t0 - t2)) + (x2 - x1) / ((t2 - t0) * (t2 - t1)));
    };
    for (std::size_t i = 1; i + 1 < n; ++i)
        stencil(i, i, &(*dx)[i], &(*ddx)[i]);
    stencil(1, 0, &(*dx)[0], &(*ddx)[0]);
    stencil(n - 2, n - 1, &(*dx)[n - 1], &(*ddx)[n - 1]);
}

InputSeries InputSeries::fromSamples(const std::vector<double>& t, const std::vector<double>& a,
                                     const std::vector<double>& b)
{
    InputSeries s;
    s.t = t;
    s.v[0][0] = a;
    s.v[1][0] = b;
    for (int k = 0; k < 2; ++k)
        differentiate(t, s.v[k][0], &s.v[k][1], &s.v[k][2]);
    return s;
}

InputDerivatives InputSeries::at(std::size_t row) const
{
    InputDerivatives d;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            d[k][j] = v[k][j][row];
    return d;
}

}  // namespace finlab
