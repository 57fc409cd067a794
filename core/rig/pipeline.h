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

    ProcessedSample process(const Sample& s);
    void setTare(const TareOffsets& tare) { tare_ = tare; }
    const TareOffsets& tare() const { return tare_; }
    const ForceMapping& mapping() const { return mapping_; }
    void resetAverages();

private:
    ForceMapping mapping_;
    TareOffsets tare_;
    CycleMeans<2> cycle_means_;  // forward, lateral
};

}  // namespace finlab
