#include "plot/chart_view.h"

#include <QApplication>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <memory>

namespace finlab::ui {

ChartView::ChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent)
{
    // Live views draw without antialiasing: with thousands of segments per frame, software
    // antialiased stroking would take most of the GUI thread. Exports are antialiased.
    setRenderHint(QPainter::Antialiasing, false);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(240, 160);
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
}

QString ChartView::title() const { return chart()->title(); }
void ChartView::setTitle(const QString& title) { chart()->setTitle(title); }

void ChartView::focusInEvent(QFocusEvent* e)
{
    QChartView::focusInEvent(e);
    emit activated(this);
}

// A hidden copy laid out at the wanted size, so text and lines keep their size instead of
// being scaled with the picture.
std::unique_ptr<ChartView> ChartView::laidOutCopy(QSize size) const
{
    std::unique_ptr<ChartView> copy(cloneForExport());
    copy->setAttribute(Qt::WA_DontShowOnScreen);
    copy->setRenderHint(QPainter::Antialiasing);
    copy->resize(size);
    copy->show();
    QCoreApplication::sendPostedEvents();
    copy->refresh();
    QCoreApplication::sendPostedEvents();
    return copy;
}

bool ChartView::exportImage(const QString& path, QSize size, QString* error) const
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (!imageSuffixes().contains(suffix)) {
        *error = tr("%1: the file name must end in .png, .svg or .pdf").arg(path);
        return false;
    }
    if (size.width() < 16 || size.height() < 16 || size.width() > 20000 || size.height() > 20000) {
        *error = tr("%1: the size %2 x %3 is outside 16..20000 pixels").arg(path).arg(size.width()).arg(size.height());
        return false;
    }
    const std::unique_ptr<ChartView> copy = laidOutCopy(size);
    auto paint = [&](QPaintDevice* device) {
        QPainter painter(device);
        painter.setRenderHint(QPainter::Antialiasing);
        copy->QWidget::render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
        return painter.end();
    };
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        paint(&image);
        ok = image.save(path, "PNG");
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(), size));
        svg.setResolution(96);  // CSS pixels: browsers show the picture at `size`
        svg.setTitle(title());
        ok = paint(&svg);
    } else {
        QPdfWriter pdf(path);
        pdf.setResolution(72);  // one pixel of the layout is one point on the page
        pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setTitle(title());
        ok = paint(&pdf);
    }
    if (ok && QFileInfo(path).size() == 0)
        ok = false;
    if (!ok)
        *error = tr("%1: cannot write the image").arg(path);
    return ok;
}

QImage ChartView::toImage(QSize size, qreal pixel_ratio) const
{
    const std::unique_ptr<ChartView> copy = laidOutCopy(size);
    QImage image(size * pixel_ratio, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(pixel_ratio);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    copy->QWidget::render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
    painter.end();
    return image;
}

}  // namespace finlab::ui
