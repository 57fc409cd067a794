#include "identification/static_model.h"

#include "io/json_file.h"
#include <QJsonArray>

namespace finlab {

double StaticModel::evaluate(const InputDerivatives& v) const
{
    double y = intercept;
    for (std::size_t j = 0; j < terms.size(); ++j)
        y += coefficients[j] * terms[j].value(v);
    return y;
}

double StaticModel::steadyState(double a, double b) const
{
    InputDerivatives v{};
    v[0][0] = a;
    v[1][0] = b;
    return evaluate(v);
}

bool StaticModel::usesB() const
{
    for (std::size_t j = 0; j < terms.size(); ++j)
        for (const RegressorFactor& f : terms[j].factors)
            if (f.signal == 1 && coefficients[j] != 0.0)
                return true;
    return false;
}

void StaticModel::writeJson(QJsonObject* o) const
{
    (*o)["target"] = target;
    (*o)["a_column"] = a_column;
    (*o)["b_column"] = b_column;
    QJsonArray names;
    QJsonObject coeffs;
    coeffs["1"] = intercept;
    for (std::size_t j = 0; j < terms.size(); ++j) {
        names.append(terms[j].name);
        coeffs[terms[j].name] = dependent_terms.contains(terms[j].name) ? QJsonValue() : QJsonValue(coefficients[j]);
    }
    (*o)["terms"] = names;
    (*o)["coefficients"] = coeffs;
    (*o)["dependent_terms"] = QJsonArray::fromStringList(dependent_terms);
    (*o)["a_range"] = QJsonArray{a_min, a_max};
    (*o)["b_range"] = QJsonArray{b_min, b_max};
}

bool StaticModel::fromJson(const QJsonObject& o, StaticModel* out, QString* error)
{
    StaticModel m;
    m.target = o.value("target").toString();
    m.a_column = o.value("a_column").toString(m.a_column);
    m.b_column = o.value("b_column").toString(m.b_column);
    if (!o.value("terms").isArray() || !o.value("coefficients").isObject()) {
        *error = QStringLiteral("a static model needs \"terms\" (array) and \"coefficients\" (object)");
        return false;
    }
    const QJsonObject coeffs = o.value("coefficients").toObject();
    if (!coeffs.value("1").isDouble()) {
        *error = QStringLiteral("coefficients: the intercept \"1\" is missing or not a number");
        return false;
    }
    m.intercept = coeffs.value("1").toDouble();
    for (const QJsonValue& v : o.value("terms").toArray()) {
        RegressorTerm t;
        if (!parseRegressorTerm(v.toString(), &t, error))
            return false;
        const QJsonValue c = coeffs.value(t.name);
        if (c.isNull()) {
            m.dependent_terms << t.name;
            m.coefficients.push_back(0.0);
        } else if (c.isDouble()) {
            m.coefficients.push_back(c.toDouble());
        } else {
            *error = QStringLiteral("coefficients: term '%1' has no value").arg(t.name);
            return false;
        }
        m.terms.push_back(t);
    }
    const QJsonArray ar = o.value("a_range").toArray(), br = o.value("b_range").toArray();
    if (ar.size() == 2 && br.size() == 2) {
        m.a_min = ar[0].toDouble();
        m.a_max = ar[1].toDouble();
        m.b_min = br[0].toDouble();
        m.b_max = br[1].toDouble();
    }
    *out = m;
    return true;
}

bool loadStaticModel(const QString& path, StaticModel* out, QString* error)
{
    QJsonObject o;
    if (!loadJsonFile(path, &o, error))
        return false;
    const QString kind = o.value("kind").toString();
    if (kind == QLatin1String("static_comparison"))
        o = o.value("recommended").toObject();
    else if (kind != QLatin1String("static")) {
        *error = QStringLiteral("%1: \"kind\" is '%2', not a static model from finlab fit").arg(path, kind);
        return false;
    }
    if (!StaticModel::fromJson(o, out, error)) {
        *error = path + ": " + *error;
        return false;
    }
    return true;
}

}  // namespace finlab
