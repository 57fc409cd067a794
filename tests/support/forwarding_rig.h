#pragma once
// A Rig that hands every call to another: the base of the tests' rig decorators, which override
// only what they change (a limit check, an injected outage).
#include "rig/rig.h"

namespace finlab::testing {

class ForwardingRig : public Rig {
public:
    explicit ForwardingRig(Rig& inner) : inner_(inner) {}
    // Not copyable: ForwardingRig(other_decorator) would pick the copy and forward to the
    // decorator's inner rig, skipping the decorator. Wrap one with ForwardingRig(static_cast<Rig&>(d)).
    ForwardingRig(const ForwardingRig&) = delete;
    ForwardingRig& operator=(const ForwardingRig&) = delete;

    QString kind() const override { return inner_.kind(); }
    QString description() const override { return inner_.description(); }
    QJsonObject metadata() const override { return inner_.metadata(); }
    RigLimits limits() const override { return inner_.limits(); }
    double sampleRateHz() const override { return inner_.sampleRateHz(); }
    bool open(QString* error) override { return inner_.open(error); }
    void close() override { inner_.close(); }
    bool setWaveform(const TailWaveform& w, QString* error) override { return inner_.setWaveform(w, error); }
    void centre() override { inner_.centre(); }
    bool read(std::vector<Sample>& out, int timeout_ms, QString* error) override { return inner_.read(out, timeout_ms, error); }
    StreamHealth health() const override { return inner_.health(); }
    void beginTest(quint64 index) override { inner_.beginTest(index); }
    bool canTow() const override { return inner_.canTow(); }
    bool tow(const TowCommand& tow, QString* error) override { return inner_.tow(tow, error); }
    void stopTow() override { inner_.stopTow(); }

protected:
    Rig& inner() const { return inner_; }

private:
    Rig& inner_;
};

}  // namespace finlab::testing
