#include "rig/pipeline.h"

namespace finlab {

AcquisitionPipeline::AcquisitionPipeline(ForceMapping mapping, TareOffsets tare)
    : mapping_(mapping), tare_(tare)
{
}

void AcquisitionPipeline::resetAverages()
{
    cycle_means_.reset();
}

ProcessedSample AcquisitionPipeline::process(const Sample& s)
{
    ProcessedSample p;
    p.raw = s;
    const Wrench tared = tare_.apply(s.wrench);
    p.forward_N = mapping_.forward(tared);
    p.lateral_N = mapping_.lateral(tared);
    cycle_means_.add(s.t_s, s.phase_cycles, {p.forward_N, p.lateral_N});
    if (cycle_means_.valid()) {
        p.forward_cycle_N = cycle_means_.mean(0);
        p.lateral_cycle_N = cycle_means_.mean(1);
    }
    return p;
}

}  // namespace finlab
