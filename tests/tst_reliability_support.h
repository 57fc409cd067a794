#pragma once
// A Rig decorator for tests: checks every waveform it is *asked* to apply against the limits of
// the rig underneath (RigLimits::check) and records each one that is outside them, then forwards
// the call. The rig underneath refuses such commands anyway; the point is to catch a caller that
// asks, since on hardware the asking is what reaches the servo link.
#include <QString>
#include <QStringList>

#include "support/forwarding_rig.h"

namespace finlab::reliability {

class LimitCheckingRig final : public testing::ForwardingRig {
public:
    explicit LimitCheckingRig(Rig& inner) : ForwardingRig(inner) {}

    bool setWaveform(const TailWaveform& w, QString* error) override
    {
        ++commands_;
        const QString why = inner().limits().check(w);
        if (!why.isEmpty())
            violations_ << QStringLiteral("a=%1 b=%2 f=%3: %4").arg(w.a_deg).arg(w.b_deg).arg(w.f_hz).arg(why);
        last_ = w;
        return inner().setWaveform(w, error);
    }
    void centre() override
    {
        ++centres_;
        last_ = {};
        inner().centre();
    }

    const QStringList& violations() const { return violations_; }
    std::size_t commands() const { return commands_; }
    std::size_t centres() const { return centres_; }
    // The last waveform asked for; {} after centre().
    const TailWaveform& last() const { return last_; }

private:
    QStringList violations_;
    std::size_t commands_ = 0, centres_ = 0;
    TailWaveform last_;
};

}  // namespace finlab::reliability
