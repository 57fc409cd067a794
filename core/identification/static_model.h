#pragma once
// The static (least-squares) model as a plain value: target = intercept + sum of coefficient *
// term, in the original units of the CSV columns. What `finlab fit` writes and what feedforward
// reads back.
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <vector>

#include "identification/regressor_terms.h"

namespace finlab {

struct StaticModel {
    QString target;          // the fitted column, e.g. forward_cycle_N
    QString a_column = "a_deg", b_column = "b_deg";
    std::vector<RegressorTerm> terms;  // without the intercept
    double intercept = 0.0;
    std::vector<double> coefficients;  // one per term; 0 for a dependent term (see dependent_terms)
    QStringList dependent_terms;       // terms the data could not tell apart from the others
    // The range of the data the model was fitted on: outside it the model extrapolates.
    double a_min = 0, a_max = 0, b_min = 0, b_max = 0;

    double evaluate(const InputDerivatives& v) const;
    // The model at a held (a, b): every derivative zero.
    double steadyState(double a, double b) const;
    bool usesB() const;

    // {"target", "terms", "coefficients": {"1": ..., term: value or null when dependent}, ...}
    void writeJson(QJsonObject* o) const;
    // Reads what writeJson wrote (also the whole output of `finlab fit`). Returns false with
    // *error naming the field.
    static bool fromJson(const QJsonObject& o, StaticModel* out, QString* error);
};

// Reads a static model from a `finlab fit` JSON file: a single fit ("kind": "static") or a
// basket comparison ("kind": "static_comparison", whose recommended basket is taken).
bool loadStaticModel(const QString& path, StaticModel* out, QString* error);

}  // namespace finlab
