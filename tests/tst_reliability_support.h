#pragma once
// A Rig decorator for tests: checks every waveform it is *asked* to apply against the limits of
// the rig underneath (RigLimits::check) and records each one that is outside them, then forwards
// the call. The rig underneath refuses such commands anyway; the point is to catch a caller that
// asks, since on hardware the asking is what reaches the servo link.
#include <QString>
#include <QStringList>

#include "rig/rig.h"

namespace finlab::reliability {

class LimitCheckingRig final : public Rig {
public:
    explicit LimitCheckingRig(Rig& inner) : inner_(inner) {}

    QString kind() const override { return inner_.kind(); }
    QString description() const override { return inner_.description(); }
    QJsonObject metadata() const override { return inner_.metadata(); }
    RigLimits limits() const override { return inner_.limits(); }
    double sampleRateHz() const override { return inner_.sampleRateHz(); }
    bool open(QString* error) override { return inner_.open(error); }
    void close() override { inner_.close(); }
    bool setWaveform(const TailWaveform& w, QString* error) override
    {
        ++commands_;
        const QString why = inner_.limits().check(w);
        if (!why.isEmpty())
            violations_ << QStringLiteral("a=%1 b=%2 f=%3: %4").arg(w.a_deg).arg(w.b_deg).arg(w.f_hz).arg(why);
        last_ = w;
        return inner_.setWaveform(w, error);
    }
    void centre() override
    {
        ++centres_;
        last_ = {};
        inner_.centre();
    }
    bool read(std::vector<Sample>& out, int timeout_ms, QString* error) override
    {
        return inner_.read(out, timeout_ms, error);
    }
    StreamHealth health() const override { return inner_.health(); }
    void beginTest(quint64 index) override { inner_.beginTest(index); }

    const QStringList& violations() const { return violations_; }
    std::size_t commands() const { return commands_; }
    std::size_t centres() const { return centres_; }
    // The last waveform asked for; {} after centre().
    const TailWaveform& last() const { return last_; }

private:
    Rig& inner_;
    QStringList violations_;
    std::size_t commands_ = 0, centres_ = 0;
    TailWaveform last_;
};

}  // namespace finlab::reliability
