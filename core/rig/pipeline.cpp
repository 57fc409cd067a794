#include "rig/pipeline.h"

namespace finlab {

AcquisitionPipeline::AcquisitionPipeline(ForceMapping mapping, TareOffsets tare)
    : mapping_(mapping), tare_(tare)
{
}

void AcquisitionPipeline::resetAverages()
{
    forward_avg_.reset();
    lateral_avg_.reset();
}

ProcessedSample AcquisitionPipeline::process(const Sample& s)
{
    ProcessedSample p;
    p.raw = s;
    const Wrench tared = tare_.apply(s.wrench);
    p.forward_N = mapping_.forward(tared);
    p.lateral_N = mapping_.lateral(tared);
    forward_avg_.add(s.t_s, s.phase_cycles, p.forward_N);
    lateral_avg_.add(s.t_s, s.phase_cycles, p.lateral_N);
    if (forward_avg_.valid()) {
        p.forward_cycle_N = forward_avg_.mean();
        p.lateral_cycle_N = lateral_avg_.mean();
    }
    return p;
}

}  // namespace finlab
