"""What the Foxglove bridge serves, without ROS: the contract's schemas and the derived signals.

The contract's topics go out as foxglove_bridge serves ROS 2 topics: message encoding
``cdr`` (the bytes as received), schema encoding ``ros2msg``, the schema text being the
message definition followed by those it depends on, as rosbag2's MCAP files embed them
(here from rosbags' generator, the one that writes our bags: a bag opened in Foxglove and
the live stream carry the same schemas). The derived signals are JSON on channels of their
own, computed from the messages as the scorer does (state minus reference at the same step).
"""
from __future__ import annotations

import functools
import json
import math

from .bag_io import TOPICS, FieldReader, typestore

SCHEMA_ENCODING = "ros2msg"
MESSAGE_ENCODING = "cdr"

TOPIC_TRACKING_ERROR = "/hfv/derived/tracking_error"
TOPIC_ADAPTIVE_ESTIMATE = "/hfv/derived/adaptive_estimate"

_STAMP = {"type": "object", "properties": {"stamp": {
    "type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}}}


def _schema(title: str, description: str, fields: dict) -> dict:
    """A JSON schema of one derived message: a header stamp (sim time), the step, the fields."""
    return {"title": title, "description": description, "type": "object",
            "properties": {"header": _STAMP, "step": {"type": "integer", "description": "plant step k"},
                           **{name: {"type": "number", "description": text} for name, text in fields.items()}}}


#: Derived channels: topic -> JSON schema.
DERIVED = {
    TOPIC_TRACKING_ERROR: _schema(
        "hfv.TrackingError", "state minus reference at the same step (one per state)",
        {"velocity_error": "V - V_ref, ft/s", "altitude_error": "h - h_ref, ft"}),
    TOPIC_ADAPTIVE_ESTIMATE: _schema(
        "hfv.AdaptiveEstimate", "the laws' adaptive estimates (one per step, once both commands arrived)",
        {"phi_hat_velocity": "phi_hat_V, estimate of ||W_V*||^2, -",
         "phi_hat_altitude": "phi_hat_h, estimate of ||W_h*||^2, -",
         "weight_norm_velocity": "sqrt(phi_hat_V), the paper's Fig. 8, -",
         "weight_norm_altitude": "sqrt(phi_hat_h), the paper's Fig. 8, -"}),
}

#: Command topic -> channel name, from the contract.
COMMAND_CHANNELS = {topic: topic.split("/")[2] for topic in TOPICS if topic.endswith("/command")}
#: Steps the first message of a pair (state and reference, two commands) waits for the other.
PAIR_WINDOW = 1000
PRUNE_PERIOD = 256


@functools.lru_cache(maxsize=None)
def ros2msg_schema(msgtype: str) -> str:
    """The ros2msg schema text of a message type ('pkg/msg/Name'), dependencies appended."""
    return typestore().generate_msgdef(msgtype, ros_version=2)[0]


def _header(t_ns: int) -> dict:
    sec, nsec = divmod(int(t_ns), 1_000_000_000)
    return {"stamp": {"sec": sec, "nsec": nsec}}


def _root(value: float) -> float:
    return math.sqrt(value) if value >= 0 else math.nan


class DerivedSignals:
    """Derived messages from the CDR bytes of the contract's topics, fed in arrival order.

    A state and its reference, and the two commands of a step, may arrive in either order
    (references are published ahead; a late subscriber gets the first ones after the flight
    has begun): the first of a pair is held, by step, until the other comes.
    """

    def __init__(self):
        self._step_vh = {topic: FieldReader(TOPICS[topic], ("step", "velocity", "altitude")).read
                         for topic in ("/hfv/state", "/hfv/reference")}
        self._commands = {topic: FieldReader(TOPICS[topic], ("step", "adaptive_estimate")).read
                          for topic in COMMAND_CHANNELS}
        self._references = {}
        self._states = {}
        self._estimates = {}

    def reference(self, data) -> dict | None:
        """The tracking error of the state of this step if it came first, else None."""
        step, v_ref, h_ref = self._step_vh["/hfv/reference"](data)
        state = self._states.pop(step, None)
        if state is None:
            self._references[step] = (v_ref, h_ref)
            return None
        return self._error(step, state, (v_ref, h_ref))

    def state(self, data, t_ns: int) -> dict | None:
        """The tracking error of this state, or None until its reference arrives."""
        step, v, h = self._step_vh["/hfv/state"](data)
        ref = self._references.pop(step, None)
        if ref is None:
            self._states[step] = (t_ns, v, h)
            _prune(self._states, step - PAIR_WINDOW)
            return None
        _prune(self._references, step)  # references of states never seen (lost on the way)
        return self._error(step, (t_ns, v, h), ref)

    @staticmethod
    def _error(step: int, state: tuple, ref: tuple) -> dict:
        t_ns, v, h = state
        return {"header": _header(t_ns), "step": step, "velocity_error": v - ref[0], "altitude_error": h - ref[1]}

    def command(self, topic: str, data, t_ns: int) -> dict | None:
        """The adaptive estimates of a step once both its commands have arrived, else None."""
        channel = COMMAND_CHANNELS[topic]
        step, phi_hat = self._commands[topic](data)
        other = self._estimates.pop(step, None)
        if other is None or other[0] == channel:
            self._estimates[step] = (channel, phi_hat)
            _prune(self._estimates, step - PAIR_WINDOW)  # commands whose pair never came
            return None
        phi = {channel: phi_hat, other[0]: other[1]}
        return {"header": _header(t_ns), "step": step,
                "phi_hat_velocity": phi["velocity"], "phi_hat_altitude": phi["altitude"],
                "weight_norm_velocity": _root(phi["velocity"]), "weight_norm_altitude": _root(phi["altitude"])}


def _prune(held: dict, below: int) -> None:
    """Drop the held messages of steps below ``below`` (every PRUNE_PERIOD steps: a scan of
    the ~1000 references held ahead costs more than the rest of a message's handling)."""
    if below % PRUNE_PERIOD == 0:
        for step in [k for k in held if k < below]:
            del held[step]


def encode(message: dict) -> bytes:
    """JSON bytes of a derived message (NaN, as JSON has none, becomes null)."""
    return json.dumps({k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                       for k, v in message.items()}).encode()
