"""Writes the request fuzzer's seed inputs: for each gaze.v1.Gaze method, one byte that
picks it (its index in the service) and a request, empty or one a user would send, valid
or at an edge. libFuzzer grows the corpus from these (scripts/fuzz.sh).

    PYTHONPATH=build/clients/python /usr/bin/python3 tests/fuzz/make_seeds.py tests/fuzz/corpus/request
"""

import math
import os
import sys

from gaze.v1 import gaze_pb2 as pb

NAN = math.nan

SEEDS = {
    "LookAt": [pb.LookAtRequest(pixel=pb.PixelTarget(u=160, v=120)),
               pb.LookAtRequest(pixel=pb.PixelTarget(u=NAN, v=0)),
               pb.LookAtRequest(direction=pb.DirectionTarget(azimuth_deg=20, elevation_deg=-10)),
               pb.LookAtRequest(direction=pb.DirectionTarget(azimuth_deg=1e308, elevation_deg=-1e308)),
               pb.LookAtRequest(egomap_target="target-1"), pb.LookAtRequest(person=True),
               pb.LookAtRequest(person=False)],
    "Poke": [pb.PokeRequest(pixel=pb.PixelTarget(u=152, v=175)),
             pb.PokeRequest(direction=pb.DirectionTarget(azimuth_deg=-7, elevation_deg=-57), action=pb.PUSH_AWAY),
             pb.PokeRequest(egomap_target="objects/0", action=pb.WATCH, watch_s=1),
             pb.PokeRequest(pixel=pb.PixelTarget(u=1, v=1), watch_s=NAN)],
    "GetPoke": [pb.GetPokeRequest(id="pokes/1"), pb.GetPokeRequest(id="pokes/-1"),
                pb.GetPokeRequest(id="pokes/99999999999999999999")],
    "ListPokes": [pb.ListPokesRequest(page_size=2, page_token="pokes/3"), pb.ListPokesRequest(page_size=-1)],
    "CancelPoke": [pb.CancelPokeRequest(id="pokes/1")],
    "WatchPoke": [pb.WatchPokeRequest(id="pokes/1")],
    "GetObject": [pb.GetObjectRequest(id="objects/0"), pb.GetObjectRequest(id="objects/")],
    "ForgetObject": [pb.ForgetObjectRequest(id="objects/7")],
    "StepSim": [pb.StepSimRequest(steps=3)],
    "PersonPoke": [pb.PersonPokeRequest(object="car", direction_deg=90), pb.PersonPokeRequest(object="unicorn"),
                   pb.PersonPokeRequest(object="ball", direction_deg=NAN)],
    "PlaceSimObject": [pb.PlaceSimObjectRequest(object="cube", table=pb.TablePlace(x=0.5, y=0.1)),
                       pb.PlaceSimObjectRequest(object="cube", table=pb.TablePlace(x=NAN, y=1e9)),
                       pb.PlaceSimObjectRequest(object="ball", away=True)],
    "GetHeadPose": [pb.GetHeadPoseRequest(camera="left_eye")],
    "StreamHeadPose": [pb.StreamHeadPoseRequest(max_poses=1)],
    "StreamGazeEvents": [pb.StreamGazeEventsRequest()],
    "SetGazeParams": [pb.GazeParams(eye_trajectory_s=0.25, neck_trajectory_s=0.75, vor_gain=1),
                      pb.GazeParams(eye_trajectory_s=-1, vor_gain=NAN)],
    "Name": [pb.NameRequest(word="ball", object="objects/0"), pb.NameRequest(word="", egomap_target="target-2"),
             pb.NameRequest(word="b" * 200, object="person", mode=pb.CORRECT), pb.NameRequest(word="ball\x00")],
    "ForgetWord": [pb.ForgetWordRequest(word="ball")],
    "ListWords": [pb.ListWordsRequest(target="objects/x")],
    "Find": [pb.FindRequest(word="car"), pb.FindRequest(word="\xff")],
    "Subscribe": [pb.SubscribeRequest(kinds=["gaze", "naming.made firm"], max_events=1),
                  pb.SubscribeRequest(after_sequence=2**63, incarnation="x")],
}


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    methods = pb.DESCRIPTOR.services_by_name["Gaze"].methods
    written = 0
    for index, method in enumerate(methods):
        requests = [b""] + [r.SerializeToString() for r in SEEDS.get(method.name, [])]
        for n, body in enumerate(requests):
            with open(os.path.join(out_dir, f"{method.name}-{n}"), "wb") as f:
                f.write(bytes([index]) + body)
            written += 1
    print(f"{written} seeds for {len(methods)} methods in {out_dir}")


if __name__ == "__main__":
    main(sys.argv[1])
