#pragma once

#include "gaze/v1/gaze.pb.h"
#include "service/stages/gaze_snapshot.h"

namespace gazed {

/// The controller's run-time settings of `s`.
void ToParamsProto(const GazeSnapshot& s, gaze::v1::GazeParams* out);

/// `s` as gRPC's GazeState: the DDS GazeState's fields by the same names
/// (ToGazeStateMessage), and the settings.
void ToGazeStateProto(const GazeSnapshot& s, gaze::v1::GazeState* out);

}  // namespace gazed
