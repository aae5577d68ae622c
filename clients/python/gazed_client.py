"""A Python client of gazed, the active-vision service, over its gRPC API (gaze.v1).

The stubs (gaze/v1/gaze_pb2.py, gaze_pb2_grpc.py, google/rpc/*_pb2.py) are generated from proto/ at build
time into build/clients/python; put that directory on PYTHONPATH. Runs on Debian 12's
python3-grpcio and python3-protobuf.
"""

import grpc

from gaze.v1 import gaze_pb2, gaze_pb2_grpc
from google.rpc import error_details_pb2, status_pb2


def _error_info(error):
    """The google.rpc.ErrorInfo gazed put in a failed call's trailers, or None."""
    for key, value in error.trailing_metadata() or ():
        if key == "grpc-status-details-bin":
            for detail in status_pb2.Status.FromString(value).details:
                info = error_details_pb2.ErrorInfo()
                if detail.Unpack(info):
                    return info
    return None


class GazedError(RuntimeError):
    """A call gazed refused or could not do: the status code, gazed's message, and for
    programs the stable `reason` (e.g. "NEVER_NAMED") and the request `field` at fault."""

    def __init__(self, call, error):
        super().__init__(f"{call}: {error.code().name}: {error.details()}")
        self.code = error.code()
        self.details = error.details()
        info = _error_info(error)
        self.reason = info.reason if info else ""
        self.field = info.metadata.get("field", "") if info else ""


class Gazed:
    """A connection to gazed at `address` ("HOST:PORT"); each call waits up to `timeout_s`."""

    def __init__(self, address="127.0.0.1:50051", timeout_s=30.0):
        self.channel = grpc.insecure_channel(address)
        self.stub = gaze_pb2_grpc.GazeStub(self.channel)
        self.timeout_s = timeout_s
        self.pb = gaze_pb2

    def call(self, method, request, timeout_s=None):
        """Calls `method` (e.g. "GetStatus") with `request`; raises GazedError if refused."""
        try:
            return getattr(self.stub, method)(request, timeout=timeout_s or self.timeout_s)
        except grpc.RpcError as error:
            raise GazedError(method, error) from None

    def status(self):
        return self.call("GetStatus", gaze_pb2.GetStatusRequest())

    def look(self, azimuth_deg, elevation_deg):
        request = gaze_pb2.LookAtRequest(direction=gaze_pb2.DirectionTarget(azimuth_deg=azimuth_deg, elevation_deg=elevation_deg))
        return self.call("LookAt", request)

    def poke(self, azimuth_deg, elevation_deg, action=gaze_pb2.SIDE_TAP, timeout_s=240.0):
        """Pokes what lies along a direction and follows the poke to its end: the last operation."""
        request = gaze_pb2.PokeRequest(direction=gaze_pb2.DirectionTarget(azimuth_deg=azimuth_deg, elevation_deg=elevation_deg),
                                       action=action)
        operation = self.call("Poke", request)
        last = operation
        try:
            for last in self.stub.WatchPoke(gaze_pb2.WatchPokeRequest(id=operation.id), timeout=timeout_s):
                pass
        except grpc.RpcError as error:
            raise GazedError("WatchPoke", error) from None
        return last

    def object_of(self, poke_id):
        """The object memory's id the poke was filed under, or None."""
        for o in self.call("ListObjects", gaze_pb2.ListObjectsRequest()).objects:
            if poke_id in o.views:
                return o.id
        return None

    def name(self, word, object_id=None, mode=gaze_pb2.HEAR):
        request = gaze_pb2.NameRequest(word=word, mode=mode)
        if object_id:
            request.object = object_id
        return self.call("Name", request)

    def find(self, word, timeout_s=60.0):
        return self.call("Find", gaze_pb2.FindRequest(word=word), timeout_s)

    def events(self, kinds=(), after_sequence=0, incarnation="", max_events=0, timeout_s=None):
        """The one result stream: yields gaze_pb2.Event, resumable after a sequence number."""
        request = gaze_pb2.SubscribeRequest(kinds=list(kinds), after_sequence=after_sequence, incarnation=incarnation,
                                            max_events=max_events)
        try:
            yield from self.stub.Subscribe(request, timeout=timeout_s)
        except grpc.RpcError as error:
            raise GazedError("Subscribe", error) from None
