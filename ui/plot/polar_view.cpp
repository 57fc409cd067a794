#include "plot/polar_view.h"

#include <QLineSeries>
#include <QPolarChart>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "io/csv_writer.h"
#include "plot/plot_history.h"
#include "plot/window_stats.h"

namespace finlab::ui {

namespace {
constexpr int kMaxTrailPoints = 300;
double chartAngle(double deg) { return deg < 0.0 ? deg + 360.0 : deg; }
}

PolarView::PolarView(QWidget* parent) : ChartView(new QPolarChart, parent)
{
    auto* polar = static_cast<QPolarChart*>(chart());
    angular_ = new QValueAxis(this);
    // 0..360 puts forward (0 deg) at the top and +lateral (90 deg) on the right.
    angular_->setRange(0, 360);
    angular_->setTickCount(9);
    angular_->setLabelFormat("%.0f");
    radial_ = new QValueAxis(this);
    showRings(0.0);
    polar->addAxis(angular_, QPolarChart::PolarOrientationAngular);
    polar->addAxis(radial_, QPolarChart::PolarOrientationRadial);
    trail_ = new QScatterSeries(this);
    trail_->setMarkerSize(5);
    trail_->setUseOpenGL(false);
    now_ = new QLineSeries(this);
    now_->setPen(QPen(QColor(200, 40, 40), 3));
    now_->setUseOpenGL(false);
    for (QXYSeries* s : {static_cast<QXYSeries*>(trail_), static_cast<QXYSeries*>(now_)}) {
        polar->addSeries(s);
        s->attachAxis(angular_);
        s->attachAxis(radial_);
    }
}

void PolarView::setSource(const PlotHistory* history, const QString& x_column, const QString& forward_column,
                          const QString& lateral_column)
{
    history_ = history;
    x_ = x_column;
    forward_ = forward_column;
    lateral_ = lateral_column;
}

void PolarView::setLabels(const QString& now, const QString& trail, const QString& radial)
{
    now_->setName(now);
    trail_->setName(trail);
    radial_->setTitleText(radial);
}

QPair<std::size_t, std::size_t> PolarView::rows() const
{
    if (!history_ || history_->rows() == 0 || history_->column(x_) < 0)
        return {0, 0};
    const auto& x = history_->values(history_->column(x_));
    if (window_s_ <= 0.0)
        return {0, history_->rows()};
    const auto r = history_->range(history_->column(x_), x.back() - window_s_, x.back());
    return {r.first, r.second};
}

void PolarView::refresh()
{
    const int fc = history_ ? history_->column(forward_) : -1;
    const int lc = history_ ? history_->column(lateral_) : -1;
    QList<QPointF> trail, now;
    double r_max = 0.0;
    magnitude_ = angle_ = NAN;
    if (fc >= 0 && lc >= 0) {
        const auto [first, last] = rows();
        const auto& f = history_->values(fc);
        const auto& l = history_->values(lc);
        // Cycle means change slowly: a few hundred evenly spaced ones show the spread.
        const std::size_t stride = std::max<std::size_t>(1, (last - first) / kMaxTrailPoints);
        for (std::size_t i = first; i < last; i += stride) {
            if (std::isnan(f[i]) || std::isnan(l[i]))
                continue;
            const ForceVector v = forceVector(f[i], l[i]);
            trail.append(QPointF(chartAngle(v.angle_deg), v.magnitude_N));
            r_max = std::max(r_max, v.magnitude_N);
        }
        for (std::size_t i = last; i > first; --i)
            if (!std::isnan(f[i - 1]) && !std::isnan(l[i - 1])) {
                const ForceVector v = forceVector(f[i - 1], l[i - 1]);
                magnitude_ = v.magnitude_N;
                angle_ = v.angle_deg;
                now = {QPointF(chartAngle(v.angle_deg), 0.0), QPointF(chartAngle(v.angle_deg), v.magnitude_N)};
                r_max = std::max(r_max, v.magnitude_N);
                break;
            }
    }
    trail_->replace(trail);
    now_->replace(now);
    showRings(r_max * 1.05);
}

void PolarView::showRings(double r_max)
{
    const RingScale rings = ringScale(r_max);
    radial_->setRange(0, rings.top);
    radial_->setTickCount(rings.ticks);
    radial_->setLabelFormat(QStringLiteral("%.%1f").arg(rings.decimals));
}

PolarView::RingScale PolarView::ringScale(double r_max)
{
    // The radius rounded up to a tidy 1-2-5 value so the rings do not jump at every refresh,
    // and rings on round steps (a fifth of 1 or 5, a quarter of 2): a quarter of 0.1 would be
    // labelled 0.03 at two decimals. The labels carry the decimals the step needs, no more.
    RingScale s;
    for (double top : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
        s.top = top;
        if (top >= r_max)
            break;
    }
    const double mantissa = s.top / std::pow(10.0, std::floor(std::log10(s.top) + 1e-9));
    s.ticks = std::abs(mantissa - 2.0) < 1e-9 ? 5 : 6;
    const double step = s.top / (s.ticks - 1);
    s.decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    return s;
}

bool PolarView::exportCsv(const QString& path, bool visible_only, QString* error) const
{
    const int xc = history_ ? history_->column(x_) : -1;
    const int fc = history_ ? history_->column(forward_) : -1;
    const int lc = history_ ? history_->column(lateral_) : -1;
    if (xc < 0 || fc < 0 || lc < 0) {
        *error = tr("%1: the plot has no data").arg(path);
        return false;
    }
    CsvWriter csv;
    if (!csv.open(path, error))
        return false;
    csv.writeMeta(QStringLiteral("plot"), title());
    csv.writeHeader({x_, forward_, lateral_, QStringLiteral("magnitude_N"), QStringLiteral("angle_deg")});
    const auto [first, last] = visible_only ? rows() : QPair<std::size_t, std::size_t>{0, history_->rows()};
    for (std::size_t i = first; i < last; ++i) {
        const double f = history_->values(fc)[i], l = history_->values(lc)[i];
        const ForceVector v = forceVector(f, l);
        csv.writeRow({history_->values(xc)[i], f, l, std::isnan(f) ? NAN : v.magnitude_N, std::isnan(f) ? NAN : v.angle_deg});
    }
    return csv.close(error);
}

ChartView* PolarView::cloneForExport() const
{
    auto* copy = new PolarView;
    copy->setSource(history_, x_, forward_, lateral_);
    copy->setWindowSeconds(window_s_);
    copy->setLabels(now_->name(), trail_->name(), radial_->titleText());
    copy->setTitle(title());
    return copy;
}

}  // namespace finlab::ui
