// plot_decimated_vs_all, plot_1h_vs_10s: one frame of a 6-channel plot (hand the points to Qt
// Charts, render offscreen) with an hour of 100 Hz history, ours (per-pixel-column decimation
// through PlotView) against every point handed over; and ours with an hour against 10 s.
// memory_per_sample_ratio: resident bytes per sample of an hour held for plotting, over the
// size of the raw sample.
#include <QChart>
#include <QChartView>
#include <QImage>
#include <QLineSeries>
#include <QPainter>
#include <QValueAxis>
#include <cmath>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "bench_metric.h"
#include "plot/plot_history.h"
#include "plot/plot_view.h"

namespace finlab::bench {

namespace {

const QStringList kChannels{"fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"};

ProcessedSample sampleAt(std::size_t k)
{
    ProcessedSample p;
    Sample& s = p.raw;
    s.t_s = k * 0.01;
    s.phase_cycles = 1.4 * s.t_s;
    s.waveform = {60, 0, 1.4};
    const double ph = 2 * std::numbers::pi * s.phase_cycles;
    // Deterministic jitter in place of noise: every pixel column has a real min/max spread.
    const double j = std::sin(k * 12.9898) * 0.5;
    s.wrench = {0.5 + j, 0.3 * std::sin(ph) + j, -2.0 + 0.3 * j, 0.045 * std::sin(ph), -0.075 - 0.03 * std::cos(2 * ph), 0.01 * j};
    p.forward_N = 0.5 + j;
    p.lateral_N = 0.3 * std::sin(ph);
    return p;
}

PlotHistory historyOf(std::size_t rows)
{
    PlotHistory h = PlotHistory::forSamples();
    for (std::size_t k = 0; k < rows; ++k)
        h.appendSample(sampleAt(k));
    return h;
}

QImage canvas() { return QImage(1200, 500, QImage::Format_ARGB32_Premultiplied); }

// One frame of ours: new data arrived, refresh (decimate + replace), render.
double ourFrame(ui::PlotView& view, QImage& image)
{
    return secondsOf([&] {
        view.invalidate();
        view.refresh();
        QPainter painter(&image);
        view.render(&painter);
    });
}

std::unique_ptr<ui::PlotView> makeView(const PlotHistory& h)
{
    auto view = std::make_unique<ui::PlotView>();
    QList<ui::SeriesSpec> specs;
    for (const QString& c : kChannels)
        specs << ui::SeriesSpec{c, c};
    view->setSource(&h, "t_s", specs);
    view->resize(1200, 500);
    view->setWindowSeconds(0.0);  // the whole history
    return view;
}

double medianOf(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

long residentBytes()
{
    std::ifstream statm("/proc/self/statm");
    long pages_total = 0, pages_resident = 0;
    statm >> pages_total >> pages_resident;
    return pages_resident * sysconf(_SC_PAGESIZE);
}

}  // namespace

std::vector<Metric> plotMetrics(const BenchOptions& o)
{
    const std::size_t hour = o.quick ? 36000 : 360000;  // quick: six minutes
    const long before = residentBytes();
    const PlotHistory long_history = historyOf(hour);
    const long after = residentBytes();
    const PlotHistory short_history = historyOf(1000);

    auto long_view = makeView(long_history);
    auto short_view = makeView(short_history);
    QImage image = canvas();
    const int frames = o.quick ? 2 : 15;
    std::vector<double> t_long, t_short;
    for (int i = 0; i < frames; ++i) {  // interleaved: both see the same machine
        t_long.push_back(ourFrame(*long_view, image));
        t_short.push_back(ourFrame(*short_view, image));
    }
    const double ours_hour = medianOf(t_long), ours_10s = medianOf(t_short);

    // Every point handed to Qt Charts, then the same offscreen render.
    auto* chart = new QChart;  // owned by all_view
    std::vector<QLineSeries*> series;
    auto* x_axis = new QValueAxis;
    auto* y_axis = new QValueAxis;
    chart->addAxis(x_axis, Qt::AlignBottom);
    chart->addAxis(y_axis, Qt::AlignLeft);
    for (qsizetype c = 0; c < kChannels.size(); ++c) {
        auto* s = new QLineSeries;
        s->setUseOpenGL(false);
        chart->addSeries(s);
        s->attachAxis(x_axis);
        s->attachAxis(y_axis);
        series.push_back(s);
    }
    QChartView all_view(chart);
    all_view.resize(1200, 500);
    const std::vector<double>& t = long_history.values(long_history.column("t_s"));
    std::vector<double> t_all;
    for (int i = 0; i < (o.quick ? 1 : 3); ++i)
        t_all.push_back(secondsOf([&] {
            for (int c = 0; c < kChannels.size(); ++c) {
                const std::vector<double>& y = long_history.values(long_history.column(kChannels[c]));
                QList<QPointF> points;
                points.reserve(static_cast<qsizetype>(t.size()));
                for (std::size_t k = 0; k < t.size(); ++k)
                    points.append(QPointF(t[k], y[k]));
                series[c]->replace(points);
            }
            x_axis->setRange(t.front(), t.back());
            y_axis->setRange(-3, 3);
            QPainter painter(&image);
            all_view.render(&painter);
        }));
    const double all_hour = medianOf(t_all);

    Metric dec;
    dec.name = "plot_decimated_vs_all";
    dec.value = ours_hour * 1e3;
    dec.baseline = all_hour * 1e3;
    dec.ratio = all_hour / ours_hour;
    dec.target = 50;
    dec.unit = "ms/frame";
    dec.note = QString("6 channels, %1 rows, 1200x500 offscreen render").arg(hour);

    Metric flat;
    flat.name = "plot_1h_vs_10s";
    flat.value = ours_hour * 1e3;
    flat.baseline = ours_10s * 1e3;
    flat.ratio = ours_hour / ours_10s;
    flat.target = 2;
    flat.at_least = false;
    flat.unit = "ms/frame";
    flat.note = "our frame with the whole hour shown over our frame with 10 s of history";

    Metric mem;
    mem.name = "memory_per_sample_ratio";
    mem.value = double(after - before) / hour;
    mem.baseline = sizeof(Sample);
    mem.ratio = mem.value / mem.baseline;
    mem.target = 3;
    mem.at_least = false;
    mem.unit = "bytes/sample";
    mem.note = QString("resident growth of a PlotHistory of %1 samples (%2 columns); raw = sizeof(Sample)")
                   .arg(hour).arg(long_history.columns().size());
    return {dec, flat, mem};
}

}  // namespace finlab::bench
