#!/usr/bin/env python3
"""A whole session with gazed from Python: status, a poke that cuts the car out, its name
heard three times, the car put back and a look away, the car found by name, and what the
session put on the event stream, resumed from the first sequence number seen.

    PYTHONPATH=build/clients/python /usr/bin/python3 clients/python/example_session.py --address 127.0.0.1:50051

Run it against gazed on the simulated robot's default scene (four objects).
"""

import argparse
import sys

from gazed_client import Gazed, GazedError


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--address", default="127.0.0.1:50051", help="gazed's gRPC address")
    args = parser.parse_args()
    gazed = Gazed(args.address)
    pb = gazed.pb

    status = gazed.status()
    print(f"gazed {status.version} on {status.robot_source}, {status.frame_rate_hz:.0f} Hz")
    first = next(gazed.events(max_events=1, timeout_s=30))
    print(f"event stream at sequence {first.sequence} (incarnation {first.incarnation})")

    # The car of the default scene lies about 7 deg right and 57 deg down from the eyes.
    poke = gazed.poke(-7, -57)
    print(f"{poke.id}: {pb.PokeStage.Name(poke.stage)} {poke.message}")
    if poke.stage != pb.DONE:
        return 1
    car = gazed.object_of(poke.id)
    print(f"{poke.id} is a view of {car}")
    for _ in range(3):
        word = gazed.name("car", car)
    print(f"'{word.word}' -> {word.target}: {word.change}, {'firm' if word.firm else 'tentative'} "
          f"({word.namings} of {word.namings_needed} namings)")
    try:
        gazed.name("car", "person")
    except GazedError as error:
        print(f"naming the person 'car' is refused: {error.code.name}")

    # The poke pushed the car about: the person puts it back, the right way up, and the
    # robot looks away.
    gazed.call("PlaceSimObject", pb.PlaceSimObjectRequest(object="car", table=pb.TablePlace(x=0.5, y=-0.05)))
    gazed.look(30, -10)
    found = gazed.find("car")
    print(f"found '{found.word}' ({found.target}) by {pb.FoundBy.Name(found.found_by)}: azimuth {found.azimuth_deg:.1f}, "
          f"elevation {found.elevation_deg:.1f} deg, {found.distance_m:.2f} m, confidence {found.confidence:.2f}, "
          f"{found.looks} looks, {found.robot_s:.1f} s robot time")
    try:
        gazed.find("boat")
    except GazedError as error:
        print(f"find 'boat': {error.code.name} ({error.reason}, field {error.field}): {error.details}")

    kinds = ("segmentation", "naming")
    print("the session on the event stream:")
    # The poke's four stages and its end, and three namings: eight events.
    for event in gazed.events(kinds, after_sequence=first.sequence, incarnation=first.incarnation, max_events=8, timeout_s=10):
        print(f"  {event.sequence:6d} {event.kind:22s} {event.object:11s} {event.detail}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
