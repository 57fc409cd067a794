#pragma once
// The project's plot widget base: a QChartView with export to PNG, SVG and PDF at any size and
// of its data to CSV. Every plot in the GUI and `finlab plot` go through this folder only, so a
// move from Qt Charts to another plotting module touches ui/plot/ and nothing else.
#include <QChartView>
#include <QImage>
#include <QSize>
#include <memory>

namespace finlab {
class PlotHistory;
}

namespace finlab::ui {

class ChartView : public QChartView {
    Q_OBJECT
public:
    explicit ChartView(QChart* chart, QWidget* parent = nullptr);

    // Redraws from the history (decimated); called by the window's ~30 Hz timer.
    virtual void refresh() = 0;
    // Writes the data behind the plot: the visible range or the whole history.
    virtual bool exportCsv(const QString& path, bool visible_only, QString* error) const = 0;
    // A copy of this plot, same source and view, not shown; used to render at another size.
    virtual ChartView* cloneForExport() const = 0;

    // PNG, SVG or PDF by the file's suffix, `size` in pixels (points for PDF).
    bool exportImage(const QString& path, QSize size, QString* error) const;
    static QStringList imageSuffixes() { return {"png", "svg", "pdf"}; }
    // The plot laid out afresh at `size` pixels and drawn into an image (e.g. for a report);
    // `pixel_ratio` > 1 draws it sharper for print at the same layout.
    QImage toImage(QSize size, qreal pixel_ratio = 1.0) const;

    QString title() const;
    void setTitle(const QString& title);

signals:
    void activated(finlab::ui::ChartView* view);

protected:
    void focusInEvent(QFocusEvent* e) override;

private:
    std::unique_ptr<ChartView> laidOutCopy(QSize size) const;
};

}  // namespace finlab::ui
