#pragma once
// The cycle-mean force as a vector in a polar chart: angle 0 straight ahead (forward), +90 deg
// towards +lateral, radius the magnitude in N. A line from the origin shows the latest cycle
// mean; dots show the cycle means over the same time window as the other plots.
#include "plot/chart_view.h"

class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace finlab::ui {

class PolarView : public ChartView {
    Q_OBJECT
public:
    explicit PolarView(QWidget* parent = nullptr);

    // Columns of the forward and lateral cycle means, and the time column.
    void setSource(const PlotHistory* history, const QString& x_column, const QString& forward_column,
                   const QString& lateral_column);
    void setWindowSeconds(double seconds) { window_s_ = seconds; }
    void setLabels(const QString& now, const QString& trail, const QString& radial);
    // The latest cycle-mean vector drawn, NaN before the first whole cycle.
    double magnitudeN() const { return magnitude_; }
    double angleDeg() const { return angle_; }
    // The rings for a largest magnitude: the outer radius, the number of rings with the centre,
    // and the decimals of their labels.
    struct RingScale {
        double top = 0.1;
        int ticks = 6;
        int decimals = 2;
    };
    static RingScale ringScale(double r_max);

    void refresh() override;
    bool exportCsv(const QString& path, bool visible_only, QString* error) const override;
    ChartView* cloneForExport() const override;

private:
    QPair<std::size_t, std::size_t> rows() const;
    void showRings(double r_max);  // the radial axis as ringScale(r_max) gives it

    const PlotHistory* history_ = nullptr;
    QString x_, forward_, lateral_;
    double window_s_ = 10.0;
    QLineSeries* now_;
    QScatterSeries* trail_;
    QValueAxis* angular_;
    QValueAxis* radial_;
    double magnitude_ = NAN;
    double angle_ = NAN;
};

}  // namespace finlab::ui
