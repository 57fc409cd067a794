#include "rig/pipeline.h"

namespace finlab {

AcquisitionPipeline::AcquisitionPipeline(ForceMapping mapping, TareOffsets tare)
    : mapping_(mapping), tare_(tare)
{
    foldTare();
}

void AcquisitionPipeline::setTare(const TareOffsets& tare)
{
    tare_ = tare;
    foldTare();
}

void AcquisitionPipeline::foldTare()
{
    const int f = mapping_.forwardChannel(), l = mapping_.lateralChannel();
    forward_ = {f, tare_.valid ? tare_.offset[f] : 0.0, mapping_.forwardScale()};
    lateral_ = {l, tare_.valid ? tare_.offset[l] : 0.0, mapping_.lateralScale()};
}

void AcquisitionPipeline::resetAverages()
{
    cycle_means_.reset();
}

}  // namespace finlab
