#pragma once
// Regressor terms of the static model, written as the user and the paper write them: `a`, `b`,
// `a2` (a squared), `b3`, `da` (time derivative of a), `ddb` (second derivative of b), products
// `a*b`, `da*b2`, and the intercept `1`.
#include <QString>
#include <QStringList>
#include <array>
#include <vector>

namespace finlab {

// Values of the two inputs and their first two time derivatives at one instant:
// [0] = a, da, dda; [1] = b, db, ddb.
using InputDerivatives = std::array<std::array<double, 3>, 2>;

struct RegressorFactor {
    int signal = 0;      // 0: a, 1: b
    int derivative = 0;  // 0, 1 or 2
    int power = 1;
};

struct RegressorTerm {
    QString name;                          // normalised: "a2", "da*b", "1"
    std::vector<RegressorFactor> factors;  // empty for the intercept

    bool isIntercept() const { return factors.empty(); }
    double value(const InputDerivatives& v) const;
    bool usesDerivatives() const;
};

// Parses one term; on failure returns false with *error naming the term.
bool parseRegressorTerm(const QString& text, RegressorTerm* out, QString* error);
// Parses a comma-separated basket ("a,b,a2,da*b"). The intercept is always part of the model and
// is not returned; writing "1" is allowed. Duplicates are refused.
bool parseBasket(const QString& text, std::vector<RegressorTerm>* out, QString* error);
QStringList termNames(const std::vector<RegressorTerm>& terms);

// a(t), b(t) and their derivatives at each sample. The derivatives are central three-point
// differences on the (possibly uneven) time column, one-sided at the ends, on the unsmoothed
// signals: a and b are commanded values, free of sensor noise, so smoothing would only blur them.
// The formulas are exact for signals quadratic in t.
struct InputSeries {
    std::vector<double> t;
    std::array<std::array<std::vector<double>, 3>, 2> v;  // v[signal][derivative][row]

    static InputSeries fromSamples(const std::vector<double>& t, const std::vector<double>& a,
                                   const std::vector<double>& b);
    std::size_t rows() const { return t.size(); }
    InputDerivatives at(std::size_t row) const;
};

// First and second derivatives of x over t; t strictly increasing, at least three points.
void differentiate(const std::vector<double>& t, const std::vector<double>& x, std::vector<double>* dx,
                   std::vector<double>* ddx);

}  // namespace finlab
