#include "control/feedforward.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>

namespace finlab {

namespace {
constexpr int kScanSteps = 600;  // 0.1 deg at a_max = 60: finer than any fitted curvature
}

bool StaticForceModel::fromTerms(const QMap<QString, double>& coefficients, StaticForceModel* out, QString* error)
{
    static const QRegularExpression factor("^(d*)([ab])([0-9]*)$");
    StaticForceModel m;
    for (auto it = coefficients.begin(); it != coefficients.end(); ++it) {
        Monomial t{it.key(), it.value()};
        if (!std::isfinite(t.c)) {
            *error = QStringLiteral("coefficient of term '%1' is not a finite number").arg(it.key());
            return false;
        }
        bool derivative = false;
        if (it.key() != QLatin1String("1")) {
            for (const QString& f : it.key().split('*')) {
                const auto match = factor.match(f.trimmed());
                if (!match.hasMatch()) {
                    *error = QStringLiteral("unknown term '%1' (terms are products of a, b, their powers "
                                            "like a2, and derivatives like da)").arg(it.key());
                    return false;
                }
                derivative = derivative || !match.captured(1).isEmpty();
                const int power = match.captured(3).isEmpty() ? 1 : match.captured(3).toInt();
                (match.captured(2) == QLatin1String("a") ? t.pa : t.pb) += power;
            }
        }
        if (!derivative)  // a held command has no rate: the term is zero in the static inverse
            m.terms_.push_back(t);
    }
    *out = m;
    return true;
}

bool StaticForceModel::readJson(const QString& path, StaticForceModel* out, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open: %2").arg(path, file.errorString());
        return false;
    }
    QJsonParseError parse{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
    if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
        *error = QStringLiteral("%1: not a JSON object (%2)").arg(path, parse.errorString());
        return false;
    }
    const QJsonObject o = doc.object();
    if (o.value("kind").toString() != QLatin1String("static")) {
        *error = QStringLiteral("%1: field \"kind\" is '%2', not 'static' (give the output of finlab fit-static)")
                     .arg(path, o.contains("kind") ? o.value("kind").toString() : QStringLiteral("missing"));
        return false;
    }
    const QJsonValue cv = o.value("coefficients");
    if (!cv.isObject() || cv.toObject().isEmpty()) {
        *error = QStringLiteral("%1: field \"coefficients\" is missing or empty").arg(path);
        return false;
    }
    QMap<QString, double> coefficients;
    const QJsonObject c = cv.toObject();
    for (auto it = c.begin(); it != c.end(); ++it) {
        if (!it.value().isDouble()) {
            *error = QStringLiteral("%1: field \"coefficients.%2\" is not a number").arg(path, it.key());
            return false;
        }
        coefficients.insert(it.key(), it.value().toDouble());
    }
    QString why;
    if (!fromTerms(coefficients, out, &why)) {
        *error = path + ": " + why;
        return false;
    }
    bool has_a = false;
    for (const Monomial& t : out->terms_)
        has_a = has_a || (t.pa > 0 && t.c != 0.0);
    if (!has_a) {
        *error = QStringLiteral("%1: the model has no term in a: the force cannot be set by the amplitude").arg(path);
        return false;
    }
    out->source_ = path;
    return true;
}

double StaticForceModel::force(double a, double b) const
{
    double f = 0.0;
    for (const Monomial& t : terms_)
        f += t.c * std::pow(a, t.pa) * std::pow(b, t.pb);
    return f;
}

QStringList StaticForceModel::terms() const
{
    QStringList names;
    for (const Monomial& t : terms_)
        names << t.name;
    return names;
}

bool StaticModelFeedforward::invert(double force, double b, double f, double* a_out, QString* why) const
{
    const double a_max = limits_.maxAmplitude(b, f);
    auto g = [&](double a) { return model_.force(a, b) - force; };
    if (g(0.0) >= 0.0) {  // even a still tail gives that much (or the model's floor is above it)
        *a_out = 0.0;
        return true;
    }
    double prev = 0.0;
    for (int i = 1; i <= kScanSteps; ++i) {
        const double a = a_max * i / kScanSteps;
        if (g(a) >= 0.0) {
            double lo = prev, hi = a;
            for (int k = 0; k < 60; ++k) {
                const double mid = 0.5 * (lo + hi);
                (g(mid) < 0.0 ? lo : hi) = mid;
            }
            *a_out = 0.5 * (lo + hi);
            return true;
        }
        prev = a;
    }
    *a_out = a_max;
    if (why)
        *why = QStringLiteral("a force of %1 N is beyond the static model's reach at b = %2 deg, f = %3 Hz "
                              "(at most %4 N with a <= %5 deg)")
                   .arg(force).arg(b).arg(f).arg(maxForce(b, f), 0, 'g', 4).arg(a_max);
    return false;
}

double StaticModelFeedforward::amplitudeFor(double force, double b, double f) const
{
    double a = 0.0;
    invert(force, b, f, &a, nullptr);
    return a;
}

double StaticModelFeedforward::maxForce(double b, double f) const
{
    const double a_max = limits_.maxAmplitude(b, f);
    double best = model_.force(0.0, b);
    for (int i = 1; i <= kScanSteps; ++i)
        best = std::max(best, model_.force(a_max * i / kScanSteps, b));
    return best;
}

QString StaticModelFeedforward::description() const
{
    return QStringLiteral("inverse static model (%1) from %2").arg(model_.terms().join(", "), model_.source());
}

}  // namespace finlab
