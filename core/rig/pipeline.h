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

    [[gnu::always_inline]] ProcessedSample process(const Sample& s)
    {
        ProcessedSample p;
        process(s, &p);
        return p;
    }
    // The same into a sample the caller keeps (the acquisition loop's "last"): no temporary.
    // Both always inlined, as the averager's add() is (see there).
    [[gnu::always_inline]] void process(const Sample& s, ProcessedSample* out);
    void setTare(const TareOffsets& tare);
    const TareOffsets& tare() const { return tare_; }
    const ForceMapping& mapping() const { return mapping_; }
    void resetAverages();

private:
    // Tare and mapping folded into (w[channel] - offset) * scale per output, forward and
    // lateral as one pair: the mapping reads one channel each, so the other four are never
    // tared. Same numbers as mapping_.forward(tare_.apply(w)), bit for bit (an untared offset is
    // 0, and x - 0 == x).
    using Pair = CycleMeans<2>::Lanes;
    void foldTare();

    ForceMapping mapping_;
    TareOffsets tare_;
    int forward_index_ = 0, lateral_index_ = 0;
    Pair offset_{}, scale_{};
    CycleMeans<2> cycle_means_;  // forward, lateral
};

// Inline: it runs for every sample of every stream.
inline void AcquisitionPipeline::process(const Sample& s, ProcessedSample* out)
{
    out->raw = s;
    const Pair force = (Pair{s.wrench[forward_index_], s.wrench[lateral_index_]} - offset_) * scale_;
    out->forward_N = force[0];
    out->lateral_N = force[1];
    cycle_means_.add(s.t_s, s.phase_cycles, force);
    const Pair cycle = cycle_means_.means();  // NaN until the window holds a whole cycle
    out->forward_cycle_N = cycle[0];
    out->lateral_cycle_N = cycle[1];
}

}  // namespace finlab
