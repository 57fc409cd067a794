#include "wizards/heatmap_view.h"

#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>

namespace finlab::ui {

namespace {
// Axis ticks at 1, 2 or 5 times a power of ten, about `count` of them over [lo, hi].
std::vector<double> ticks(double lo, double hi, int count)
{
    std::vector<double> out;
    if (!(hi > lo))
        return {lo};
    const double raw = (hi - lo) / std::max(1, count);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        out.push_back(std::abs(v) < 1e-12 ? 0.0 : v);
    return out;
}
}  // namespace

HeatmapView::HeatmapView(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(320, 240);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HeatmapView::setCells(std::vector<HeatCell> cells, double x_step, double y_step)
{
    cells_ = std::move(cells);
    x_step_ = x_step > 0.0 ? x_step : 1.0;
    y_step_ = y_step > 0.0 ? y_step : 1.0;
    update();
}

void HeatmapView::setTitles(const QString& title, const QString& x, const QString& y, const QString& value)
{
    title_ = title;
    x_title_ = x;
    y_title_ = y;
    value_title_ = value;
    update();
}

std::optional<double> HeatmapView::valueAt(double x, double y) const
{
    for (const HeatCell& c : cells_)
        if (std::abs(c.x - x) < 1e-6 && std::abs(c.y - y) < 1e-6)
            return c.value;
    return std::nullopt;
}

double HeatmapView::scaleLimit() const
{
    double m = 0.0;
    for (const HeatCell& c : cells_)
        m = std::max(m, std::abs(c.value));
    return m > 0.0 ? m : 1.0;
}

QColor HeatmapView::colourFor(double value, double limit) const
{
    // Diverging blue - white - red (the ColorBrewer RdBu end colours): the sign of a force matters
    // as much as its size.
    const double t = std::clamp(value / limit, -1.0, 1.0);
    const QColor end = t >= 0.0 ? QColor(178, 24, 43) : QColor(33, 102, 172);
    const double k = std::abs(t);
    return QColor::fromRgbF(1.0 + (end.redF() - 1.0) * k, 1.0 + (end.greenF() - 1.0) * k, 1.0 + (end.blueF() - 1.0) * k);
}

void HeatmapView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    paint(p, rect());
}

void HeatmapView::paint(QPainter& p, const QRectF& area) const
{
    const QFontMetricsF fm(p.font());
    const double line = fm.height();
    p.setPen(palette().color(QPalette::Text));
    QFont bold = p.font();
    bold.setBold(true);
    p.setFont(bold);
    p.drawText(QRectF(area.left(), area.top() + 2, area.width(), line), Qt::AlignCenter, title_);
    p.setFont(font());

    const double bar_w = 14, bar_labels = fm.horizontalAdvance("-0.000") + 8;
    const QRectF plot(area.left() + 2.2 * line + fm.horizontalAdvance("60"), area.top() + 1.6 * line,
                      area.width() - (2.2 * line + fm.horizontalAdvance("60")) - bar_w - bar_labels - line - 16,
                      area.height() - 1.6 * line - 2.6 * line);
    if (plot.width() < 20 || plot.height() < 20)
        return;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    if (!cells_.empty()) {
        const auto [xmin, xmax] = std::minmax_element(cells_.begin(), cells_.end(), [](auto& a, auto& b) { return a.x < b.x; });
        const auto [ymin, ymax] = std::minmax_element(cells_.begin(), cells_.end(), [](auto& a, auto& b) { return a.y < b.y; });
        x0 = xmin->x - x_step_ / 2;
        x1 = xmax->x + x_step_ / 2;
        y0 = ymin->y - y_step_ / 2;
        y1 = ymax->y + y_step_ / 2;
    }
    auto px = [&](double x) { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); };
    auto py = [&](double y) { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); };
    auto cellRect = [&](double x, double y) {
        return QRectF(QPointF(px(x - x_step_ / 2), py(y + y_step_ / 2)), QPointF(px(x + x_step_ / 2), py(y - y_step_ / 2)));
    };

    p.fillRect(plot, QColor(225, 225, 225));  // untested or forbidden points
    const double limit = scaleLimit();
    for (const HeatCell& c : cells_)
        p.fillRect(cellRect(c.x, c.y).adjusted(0, 0, 0.5, 0.5), colourFor(c.value, limit));

    // The controllable range: one outlined column of cells per qualifying frequency.
    if (!outline_.empty()) {
        QPainterPath path;
        for (const HeatOutline& o : outline_)
            path.addRect(QRectF(cellRect(o.x, o.y_max).topLeft(), cellRect(o.x, o.y_min).bottomRight()));
        p.setPen(QPen(QColor(20, 20, 20), 2.0, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path.simplified());
    }
    if (marker_) {
        const QPointF c(px(marker_->x()), py(marker_->y()));
        const double r = std::clamp(std::min(cellRect(0, 0).width(), cellRect(0, 0).height()) * 0.45, 5.0, 12.0);
        p.setPen(QPen(Qt::black, 2.0));
        p.setBrush(QColor(255, 215, 0));
        QPolygonF star;
        for (int k = 0; k < 10; ++k) {
            const double angle = M_PI / 2 + k * M_PI / 5;
            const double rr = k % 2 ? r * 0.45 : r;
            star << QPointF(c.x() + rr * std::cos(angle), c.y() - rr * std::sin(angle));
        }
        p.drawPolygon(star);
    }

    const QColor text = palette().color(QPalette::Text);
    p.setPen(text);
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    for (double t : ticks(x0, x1, 8)) {
        p.drawLine(QPointF(px(t), plot.bottom()), QPointF(px(t), plot.bottom() + 4));
        p.drawText(QRectF(px(t) - 30, plot.bottom() + 5, 60, line), Qt::AlignHCenter | Qt::AlignTop, QString::number(t, 'g', 4));
    }
    for (double t : ticks(y0, y1, 6)) {
        p.drawLine(QPointF(plot.left() - 4, py(t)), QPointF(plot.left(), py(t)));
        p.drawText(QRectF(plot.left() - 64, py(t) - line / 2, 58, line), Qt::AlignRight | Qt::AlignVCenter, QString::number(t, 'g', 4));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + 1.3 * line, plot.width(), line), Qt::AlignCenter, x_title_);
    p.save();
    p.translate(area.left() + 2, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, 0, plot.height(), line), Qt::AlignCenter, y_title_);
    p.restore();

    // Colour bar.
    const QRectF bar(plot.right() + line, plot.top(), bar_w, plot.height());
    QLinearGradient g(bar.bottomLeft(), bar.topLeft());
    for (int k = 0; k <= 10; ++k)
        g.setColorAt(k / 10.0, colourFor(-limit + 2 * limit * k / 10.0, limit));
    p.fillRect(bar, g);
    p.drawRect(bar);
    for (double v : {-limit, -limit / 2, 0.0, limit / 2, limit}) {
        const double y = bar.bottom() - (v + limit) / (2 * limit) * bar.height();
        p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 3, y));
        p.drawText(QRectF(bar.right() + 5, y - line / 2, bar_labels, line), Qt::AlignLeft | Qt::AlignVCenter,
                   QString::number(v, 'f', limit < 0.1 ? 4 : 3));
    }
    p.drawText(QRectF(bar.left() - 20, plot.bottom() + 1.3 * line, bar_w + bar_labels + 20, line), Qt::AlignCenter, value_title_);
}

bool HeatmapView::exportImage(const QString& path, QSize size, QString* error) const
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg")) {
        *error = tr("%1: the file name must end in .png or .svg").arg(path);
        return false;
    }
    bool ok = false;
    auto draw = [&](QPaintDevice* device) {
        QPainter p(device);
        p.setRenderHint(QPainter::Antialiasing);
        p.setFont(font());
        p.fillRect(QRect(QPoint(), size), Qt::white);
        paint(p, QRect(QPoint(), size));
        return p.end();
    };
    if (suffix == QLatin1String("png")) {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        ok = draw(&image) && image.save(path, "PNG");
    } else {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(), size));
        svg.setResolution(96);
        svg.setTitle(title_);
        ok = draw(&svg);
    }
    if (ok && QFileInfo(path).size() == 0)
        ok = false;
    if (!ok)
        *error = tr("%1: cannot write the image").arg(path);
    return ok;
}

}  // namespace finlab::ui
