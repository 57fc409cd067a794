#include "io/sample_csv.h"

#include <QDateTime>
#include <QJsonDocument>
#include <cmath>

#include "finlab_version.h"

namespace finlab {

QStringList sampleCsvColumns()
{
    return {"t_s", "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm", "theta_deg", "a_deg", "b_deg", "f_Hz",
            "forward_N", "lateral_N", "forward_cycle_N", "lateral_cycle_N"};
}

bool SampleCsvWriter::open(const QString& path, const SampleCsvHeader& header, QString* error)
{
    return open(path, header, {}, error);
}

bool SampleCsvWriter::open(const QString& path, const SampleCsvHeader& header, const QStringList& extra_columns,
                           QString* error)
{
    if (!csv_.open(path, error))
        return false;
    auto compact = [](const QJsonObject& o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)); };
    csv_.writeMeta("software", QStringLiteral("FinLab %1").arg(FINLAB_VERSION));
    csv_.writeMeta("created", QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    csv_.writeMeta("rig", compact(header.rig));
    for (auto it = header.rig.begin(); it != header.rig.end(); ++it)
        if (it.key() == QLatin1String("fin") || it.key() == QLatin1String("seed") || it.key() == QLatin1String("bar_length_m"))
            csv_.writeMeta(it.key(), it.value().isDouble() ? QString::number(it.value().toDouble()) : it.value().toString());
    csv_.writeMeta("force_source", ForceMapping::sourceName(header.mapping.source));
    csv_.writeMeta("bar_length_used_m", QString::number(header.mapping.bar_length_m));
    QStringList tare;
    for (double v : header.tare.offset)
        tare << QString::number(v, 'g', 8);
    csv_.writeMeta("tare_offsets", header.tare.valid ? tare.join(QLatin1Char(' ')) + " (Fx Fy Fz N, Mx My Mz N*m)" : "none");
    csv_.writeMeta("parameters", compact(header.parameters));
    csv_.writeHeader(sampleCsvColumns() + extra_columns);
    row_.resize(sampleCsvColumns().size());
    return csv_.flush(error);
}

void SampleCsvWriter::write(const ProcessedSample& s) { write(s, {}); }

void SampleCsvWriter::write(const ProcessedSample& s, const std::vector<double>& extra)
{
    const Sample& r = s.raw;
    row_ = {r.t_s, r.wrench[0], r.wrench[1], r.wrench[2], r.wrench[3], r.wrench[4], r.wrench[5],
            r.theta_deg, r.waveform.a_deg, r.waveform.b_deg, r.waveform.f_hz,
            toMicro(s.forward_N), toMicro(s.lateral_N), toMicro(s.forward_cycle_N), toMicro(s.lateral_cycle_N)};
    for (double v : extra)
        row_.push_back(toMicro(v));
    csv_.writeRow(row_);
    ++rows_;
}

}  // namespace finlab
