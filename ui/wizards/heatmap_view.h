#pragma once
// A sweep's mean force over the (f, a) plane at one offset: one cell per tested point, coloured
// on a diverging scale centred on 0 N (red pushes forward / to +lateral, blue the other way),
// with a colour bar, axis labels, the best regime marked and the controllable range outlined.
//
// Hand-painted with QPainter: Qt Charts has no heatmap or colour-bar series, and a grid of
// rectangles keeps every cell exact (no interpolation between tests, untested points blank).
#include <QRectF>
#include <QWidget>
#include <optional>
#include <vector>

namespace finlab::ui {

struct HeatCell {
    double x = 0.0;  // f, Hz
    double y = 0.0;  // a, deg
    double value = 0.0;
};

// A vertical run of cells to outline: at x, from y_min to y_max (the controllable a range at f).
struct HeatOutline {
    double x = 0.0;
    double y_min = 0.0, y_max = 0.0;
};

class HeatmapView : public QWidget {
    Q_OBJECT
public:
    explicit HeatmapView(QWidget* parent = nullptr);

    // x_step and y_step: the grid's spacing (cell size). Cells need not fill the grid.
    void setCells(std::vector<HeatCell> cells, double x_step, double y_step);
    void setTitles(const QString& title, const QString& x, const QString& y, const QString& value);
    void setMarker(std::optional<QPointF> best) { marker_ = best; update(); }
    void setOutline(std::vector<HeatOutline> outline) { outline_ = std::move(outline); update(); }

    const std::vector<HeatCell>& cells() const { return cells_; }
    std::optional<double> valueAt(double x, double y) const;
    std::optional<QPointF> marker() const { return marker_; }
    // The colour scale runs from -scaleLimit() to +scaleLimit().
    double scaleLimit() const;

    // PNG or SVG by the suffix, laid out at `size` pixels.
    bool exportImage(const QString& path, QSize size, QString* error) const;
    QSize sizeHint() const override { return {520, 380}; }

protected:
    void paintEvent(QPaintEvent* e) override;

private:
    void paint(QPainter& p, const QRectF& area) const;
    QColor colourFor(double value, double limit) const;

    std::vector<HeatCell> cells_;
    double x_step_ = 1.0, y_step_ = 1.0;
    QString title_, x_title_, y_title_, value_title_;
    std::optional<QPointF> marker_;
    std::vector<HeatOutline> outline_;
};

}  // namespace finlab::ui
