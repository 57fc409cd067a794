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
    forward_index_ = mapping_.forwardChannel();
    lateral_index_ = mapping_.lateralChannel();
    offset_ = tare_.valid ? Pair{tare_.offset[forward_index_], tare_.offset[lateral_index_]} : Pair{0.0, 0.0};
    scale_ = Pair{mapping_.forwardScale(), mapping_.lateralScale()};
}

void AcquisitionPipeline::resetAverages()
{
    cycle_means_.reset();
}

}  // namespace finlab
