#pragma once

#include "clients/gazectl_args.h"

namespace gazectl {

/// Each verb prints its result to stdout, errors to stderr, and returns the exit code:
/// 0 ok, 1 gazed unreachable, failing, or not done within --timeout.

/// `status`: GetStatus over gRPC.
int RunStatus(const Args& args);
/// `sim time|pause|resume|reset|step N|step --frames N`: the simulation clock. @throws UsageError.
int RunSim(const Args& args);
/// `health`: grpc.health.v1 Check of the whole server.
int RunHealth(const Args& args);
/// `headpose [--camera NAME] [--follow N]`: flat-track's pose over gRPC, all N within
/// --timeout. @throws UsageError.
int RunHeadPose(const Args& args);
/// `look ...`: LookAt over gRPC, waits for fixation. @throws UsageError.
int RunLook(const Args& args);
/// `egomap`: GetEgomap over gRPC.
int RunEgomap(const Args& args);
/// `gaze [...]`: SetGazeParams (if any given) and GetGazeState. @throws UsageError.
int RunGaze(const Args& args);
/// `watch gaze [--count N]`: StreamGazeEvents, all N within --timeout. @throws UsageError.
int RunWatchGaze(const Args& args);
/// `snapshot [--out DIR]`: GetSnapshot over gRPC, its images written as PNGs into DIR.
/// @throws UsageError.
int RunSnapshot(const Args& args);
/// `watch frames [--count N] [--camera NAME]`: subscribes to a camera topic over DDS, all N
/// frames within --timeout. @throws UsageError.
int RunWatchFrames(const Args& args);

/// `poke ...`: Poke over gRPC, followed with WatchPoke to the end; or CancelPoke.
/// @throws UsageError.
int RunPoke(const Args& args);
/// `pokes [--limit N]`: ListPokes. @throws UsageError.
int RunPokes(const Args& args);

/// `objects`: ListObjects.
int RunObjects(const Args& args);
/// `object ID [--out DIR] [--forget]`: GetObject, or ForgetObject. @throws UsageError.
int RunObject(const Args& args);
/// `recognise [--out DIR]`: RecogniseOnce. @throws UsageError.
int RunRecognise(const Args& args);

/// `name WORD ...`: Name, or ForgetWord. @throws UsageError.
int RunName(const Args& args);
/// `words [ID]`: ListWords. @throws UsageError.
int RunWords(const Args& args);
/// `find WORD`: Find. @throws UsageError.
int RunFind(const Args& args);
/// `events ...`: Subscribe, all N within --timeout. @throws UsageError.
int RunEvents(const Args& args);
/// `call METHOD [JSON]`: any unary method the server describes by reflection, request and
/// reply as JSON. @throws UsageError.
int RunCall(const Args& args);

}  // namespace gazectl
