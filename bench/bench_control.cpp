// tracking_rmse_ratio: the half-sine RMSE of the best auto-tuned controller over the paper's
// FF-PI gains, same run length and seed (the whole `finlab track --auto` chain).
// latency_p99_share: 99th percentile of the time from a frame's bytes arriving to the
// controller's new command (parse, decode, pipeline, controller, command), over the 10 ms frame
// interval.
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <cmath>
#include <numbers>

#include "bench_metric.h"
#include "control/tracking_runner.h"
#include "devices/ft300_frame_parser.h"
#include "rig/sim/sim_rig.h"

namespace finlab::bench {

namespace {

Metric trackingMetric(const BenchOptions& o)
{
    Metric m;
    m.name = "tracking_rmse_ratio";
    m.target = 0.5;
    m.at_least = false;
    m.unit = "N";
    QTemporaryDir dir;
    QProcess p;
    const QString finlab = QDir(QCoreApplication::applicationDirPath()).filePath("finlab");
    const QString duration = o.quick ? "20" : "60";
    p.start(finlab, {"track", "--rig", "sim", "--auto", "--reference", "half-sine:min=0.15,max=0.5,period=10",
                     "--duration", duration, "--out", dir.path()});
    if (!p.waitForFinished(300000) || p.exitCode() != 0) {
        m.note = "finlab track --auto failed: " + QString::fromUtf8(p.readAllStandardError()).trimmed();
        m.ratio = m.value = m.baseline = NAN;
        return m;
    }
    QFile f(dir.filePath("comparison.json"));
    f.open(QIODevice::ReadOnly);
    const QJsonObject c = QJsonDocument::fromJson(f.readAll()).object();
    m.value = c["auto"].toObject()["rmse_N"].toDouble();
    m.baseline = c["paper_ff_pi"].toObject()["rmse_N"].toDouble();
    m.ratio = m.value / m.baseline;
    m.note = QString("seed 1, half-sine 0.15..0.5 N over 10 s, %1 s; auto: %2")
                 .arg(duration, c["auto"].toObject()["tuning"].toString());
    return m;
}

Metric latencyMetric(const BenchOptions& o)
{
    SimRigConfig config;
    SimRig rig(config);  // takes the commands; its limit check is part of the path
    QString error;
    rig.open(&error);
    TrackingConfig tc;
    ForceReference::parse("half-sine:min=0.15,max=0.5,period=10", &tc.reference, &error);
    tc.pid.gains.Kp = 37.5;
    tc.pid.gains.Ki = 90.4;
    tc.limits = rig.limits();
    tc.duration_s = 1e9;
    TrackingRunner runner(rig, tc);
    Ft300FrameParser parser;
    AcquisitionPipeline pipeline;
    std::vector<RawWrench> frames;
    const int n = o.quick ? 5000 : 200000;
    std::vector<double> latency;
    latency.reserve(n);
    for (int k = 0; k < n; ++k) {
        const double ph = 2 * std::numbers::pi * 1.4 * k * 0.01;
        const std::vector<std::uint8_t> bytes =
            encodeFt300Frame(encodeWrench({0.4, 0.3 * std::sin(ph), -2, 0.045 * std::sin(ph), -0.06 - 0.03 * std::cos(2 * ph), 0}));
        const auto t0 = Clock::now();
        frames.clear();
        parser.feed(bytes.data(), bytes.size(), frames);
        Sample s;
        s.t_s = k * 0.01;
        s.phase_cycles = 1.4 * s.t_s;
        s.waveform = {30, 0, 1.4};
        s.wrench = decodeWrench(frames.front());
        runner.consume(pipeline.process(s));
        latency.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(latency.begin(), latency.end());
    const double p99 = latency[static_cast<std::size_t>(0.99 * (latency.size() - 1))];
    Metric m;
    m.name = "latency_p99_share";
    m.value = p99 * 1e6;
    m.baseline = 10000.0;
    m.ratio = m.value / m.baseline;
    m.target = 0.01;
    m.at_least = false;
    m.unit = "us";
    m.note = QString("p99 of %1 frames: parse + decode + pipeline + PI with feedback every sample + command").arg(n);
    return m;
}

}  // namespace

std::vector<Metric> controlMetrics(const BenchOptions& o) { return {trackingMetric(o), latencyMetric(o)}; }

}  // namespace finlab::bench
