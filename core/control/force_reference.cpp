#include "control/force_reference.h"

#include <QMap>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/csv_table.h"

namespace finlab {

namespace {
// key=value pairs; *error names the key that is unknown, missing or not a number.
bool readFields(const QString& kind, const QString& body, const QStringList& required, const QStringList& optional,
                QMap<QString, double>* out, QString* error)
{
    for (const QString& part : body.split(',', Qt::SkipEmptyParts)) {
        const int eq = part.indexOf('=');
        const QString key = part.left(eq).trimmed();
        if (eq < 0 || (!required.contains(key) && !optional.contains(key))) {
            *error = QStringLiteral("--reference %1: unknown field '%2' (fields: %3)")
                         .arg(kind, part, (required + optional).join(", "));
            return false;
        }
        bool ok = false;
        const double v = part.mid(eq + 1).trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            *error = QStringLiteral("--reference %1: %2 = '%3' is not a number").arg(kind, key, part.mid(eq + 1));
            return false;
        }
        out->insert(key, v);
    }
    for (const QString& key : required)
        if (!out->contains(key)) {
            *error = QStringLiteral("--reference %1: field '%2' is missing").arg(kind, key);
            return false;
        }
    return true;
}
}  // namespace

bool ForceReference::parse(const QString& spec, ForceReference* out, QString* error)
{
    const int colon = spec.indexOf(':');
    const QString kind = spec.left(colon);
    const QString body = colon < 0 ? QString() : spec.mid(colon + 1);
    ForceReference r;
    r.spec_ = spec;
    QMap<QString, double> f;
    if (kind == QLatin1String("step")) {
        if (!readFields(kind, body, {"to"}, {"from", "at"}, &f, error))
            return false;
        r.kind_ = Kind::Step;
        r.p0_ = f.value("from", 0.0);
        r.p1_ = f.value("to");
        r.p2_ = f.value("at", 1.0);
        if (r.p2_ < 0.0) {
            *error = QStringLiteral("--reference step: at = %1 s must not be negative").arg(r.p2_);
            return false;
        }
    } else if (kind == QLatin1String("half-sine")) {
        if (!readFields(kind, body, {"min", "max", "period"}, {}, &f, error))
            return false;
        r.kind_ = Kind::HalfSine;
        r.p0_ = f.value("min");
        r.p1_ = f.value("max");
        r.p2_ = f.value("period");
        if (r.p2_ <= 0.0) {
            *error = QStringLiteral("--reference half-sine: period = %1 s must be greater than 0").arg(r.p2_);
            return false;
        }
        if (r.p1_ < r.p0_) {
            *error = QStringLiteral("--reference half-sine: max = %1 N is below min = %2 N").arg(r.p1_).arg(r.p0_);
            return false;
        }
    } else if (kind == QLatin1String("ramp")) {
        if (!readFields(kind, body, {"from", "to", "duration"}, {"at"}, &f, error))
            return false;
        r.kind_ = Kind::Ramp;
        r.p0_ = f.value("from");
        r.p1_ = f.value("to");
        r.p2_ = f.value("at", 0.0);
        r.p3_ = f.value("duration");
        if (r.p3_ <= 0.0 || r.p2_ < 0.0) {
            *error = QStringLiteral("--reference ramp: duration must be > 0 s and at >= 0 s");
            return false;
        }
    } else if (kind == QLatin1String("csv")) {
        CsvTable t;
        if (body.isEmpty()) {
            *error = QStringLiteral("--reference csv: give the file, csv:FILE");
            return false;
        }
        if (!CsvTable::read(body, &t, error))
            return false;
        for (const char* c : {"t_s", "reference_N"})
            if (t.column(QLatin1String(c)) < 0) {
                *error = QStringLiteral("%1: no column '%2' (a profile has t_s, reference_N)").arg(body, QLatin1String(c));
                return false;
            }
        r.kind_ = Kind::Profile;
        r.t_ = t.values("t_s");
        r.r_ = t.values("reference_N");
        if (r.t_.empty()) {
            *error = QStringLiteral("%1: no rows").arg(body);
            return false;
        }
        for (std::size_t i = 0; i < r.t_.size(); ++i) {
            // Line numbers count the header (and metadata lines, which a profile normally lacks).
            const int line = static_cast<int>(i) + 2 + static_cast<int>(t.meta.size());
            if (!std::isfinite(r.t_[i]) || !std::isfinite(r.r_[i])) {
                *error = QStringLiteral("%1:%2: empty cell").arg(body).arg(line);
                return false;
            }
            if (i > 0 && r.t_[i] <= r.t_[i - 1]) {
                *error = QStringLiteral("%1:%2: t_s = %3 does not increase").arg(body).arg(line).arg(r.t_[i]);
                return false;
            }
        }
    } else {
        *error = QStringLiteral("--reference: unknown kind '%1' (step:…, half-sine:…, ramp:…, csv:FILE)").arg(kind);
        return false;
    }
    *out = std::move(r);
    return true;
}

double ForceReference::at(double t) const
{
    switch (kind_) {
    case Kind::Step: return t < p2_ ? p0_ : p1_;
    case Kind::HalfSine: return p0_ + (p1_ - p0_) * std::abs(std::sin(std::numbers::pi * t / p2_));
    case Kind::Ramp: return p0_ + (p1_ - p0_) * std::clamp((t - p2_) / p3_, 0.0, 1.0);
    case Kind::Profile: {
        if (t <= t_.front()) return r_.front();
        if (t >= t_.back()) return r_.back();
        const auto it = std::upper_bound(t_.begin(), t_.end(), t);
        const std::size_t i = static_cast<std::size_t>(it - t_.begin());
        const double u = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
        return r_[i - 1] + u * (r_[i] - r_[i - 1]);
    }
    }
    return 0.0;
}

double ForceReference::minOver(double duration) const
{
    double m = at(0.0);
    for (double t = 0.0; t <= duration; t += 0.01)
        m = std::min(m, at(t));
    for (std::size_t i = 0; i < t_.size() && t_[i] <= duration; ++i)
        m = std::min(m, r_[i]);
    return m;
}

double ForceReference::maxOver(double duration) const
{
    double m = at(0.0);
    for (double t = 0.0; t <= duration; t += 0.01)
        m = std::max(m, at(t));
    for (std::size_t i = 0; i < t_.size() && t_[i] <= duration; ++i)
        m = std::max(m, r_[i]);
    return m;
}

double ForceReference::firstCycleEnd() const
{
    switch (kind_) {
    case Kind::Step: return p2_;
    case Kind::HalfSine: return p2_;
    case Kind::Ramp: return p2_;
    case Kind::Profile: return t_.front();
    }
    return 0.0;
}

}  // namespace finlab
