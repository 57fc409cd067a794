#include "control/feedforward.h"

#include <algorithm>

namespace finlab {

namespace {
constexpr int kScanSteps = 600;  // 0.1 deg over 60 deg: finer than any fitted curvature
}

StaticModelFeedforward::StaticModelFeedforward(StaticModel model, RigLimits limits, QString source)
    : inverse_(std::move(model), limits, true), source_(std::move(source))
{
}

std::shared_ptr<StaticModelFeedforward> StaticModelFeedforward::load(const QString& path, RigLimits limits, QString* error)
{
    StaticModel m;
    if (!loadStaticModel(path, &m, error))
        return nullptr;
    bool has_a = false;
    for (std::size_t j = 0; j < m.terms.size(); ++j)
        for (const RegressorFactor& f : m.terms[j].factors)
            has_a = has_a || (f.signal == 0 && f.derivative == 0 && m.coefficients[j] != 0.0);
    if (!has_a) {
        *error = QStringLiteral("%1: the model has no term in a: the force cannot be set by the amplitude").arg(path);
        return nullptr;
    }
    return std::make_shared<StaticModelFeedforward>(m, limits, path);
}

bool StaticModelFeedforward::invert(double force, double b, double f, double* a, QString* why) const
{
    FeedforwardCommand c;
    QString error;
    if (inverse_.amplitudeFor(force, b, f, &c, &error)) {
        *a = c.a_deg;
        return true;
    }
    double lo = 0.0, hi = 0.0;
    QString ignored;
    if (inverse_.allowedAmplitudes(b, f, &lo, &hi, &ignored))
        *a = force > maxForce(b, f) ? hi : lo;
    else
        *a = 0.0;
    if (why)
        *why = error;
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
    double lo = 0.0, hi = 0.0;
    QString error;
    if (!inverse_.allowedAmplitudes(b, f, &lo, &hi, &error))
        return 0.0;
    double best = model().steadyState(lo, b);
    for (int i = 1; i <= kScanSteps; ++i)
        best = std::max(best, model().steadyState(lo + (hi - lo) * i / kScanSteps, b));
    return best;
}

QString StaticModelFeedforward::description() const
{
    return QStringLiteral("inverse static model (%1) from %2")
        .arg(termNames(model().terms).join(", "), source_.isEmpty() ? QStringLiteral("memory") : source_);
}

}  // namespace finlab
