#pragma once
// Sample -> tare -> force mapping -> cycle averager. One instance per acquisition stream; it
// runs on whichever thread reads the rig (never the GUI thread).
#include "rig/force_mapping.h"
#include "rig/sample.h"
#include "signal/cycle_averager.h"

namespace finlab {

class AcquisitionPipeline {
public:
    explicit AcquisitionPipeline(ForceMapping mapping = {}, TareOffsets tare = {});

    ProcessedSample process(const Sample& s)
    {
        ProcessedSample p;
        process(s, &p);
        return p;
    }
    // The same into a sample the caller keeps (the acquisition loop's "last"): no temporary.
    void process(const Sample& s, ProcessedSample* out);
    void setTare(const TareOffsets& tare);
    const TareOffsets& tare() const { return tare_; }
    const ForceMapping& mapping() const { return mapping_; }
    void resetAverages();

private:
    // Tare and mapping folded into (w[channel] - offset) * scale per output: the mapping reads
    // one channel each, so the other four are never tared. Same numbers as
    // mapping_.forward(tare_.apply(w)), bit for bit (an untared offset is 0, and x - 0 == x).
    struct Channel {
        int index;
        double offset, scale;
    };
    void foldTare();

    ForceMapping mapping_;
    TareOffsets tare_;
    Channel forward_{}, lateral_{};
    CycleMeans<2> cycle_means_;  // forward, lateral
};

// Inline: it runs for every sample of every stream.
inline void AcquisitionPipeline::process(const Sample& s, ProcessedSample* out)
{
    out->raw = s;
    out->forward_N = (s.wrench[forward_.index] - forward_.offset) * forward_.scale;
    out->lateral_N = (s.wrench[lateral_.index] - lateral_.offset) * lateral_.scale;
    cycle_means_.add(s.t_s, s.phase_cycles, {out->forward_N, out->lateral_N});
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const bool valid = cycle_means_.valid();
    out->forward_cycle_N = valid ? cycle_means_.mean(0) : nan;
    out->lateral_cycle_N = valid ? cycle_means_.mean(1) : nan;
}

}  // namespace finlab
