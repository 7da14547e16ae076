"""The graph's contract, written once: topics, message fields per channel, QoS, the
supervisor's lines, exit statuses. Pure Python (no rclpy): a user, a bag tool or a test
reads it without ROS; hfv_runtime.node_runtime builds the rclpy QoS profiles from QOS.
"""
from __future__ import annotations

CHANNELS = ("velocity", "altitude")

TOPIC_STATE = "/hfv/state"
TOPIC_REFERENCE = "/hfv/reference"
TOPIC_COMMAND = {"velocity": "/hfv/velocity/command", "altitude": "/hfv/altitude/command"}
TOPIC_EVENTS = "/hfv/events"
TOPIC_CLOCK = "/clock"

#: topic -> message type (rosbag2 / rosbags spelling)
TOPICS = {
    TOPIC_STATE: "hfv_msgs/msg/State",
    TOPIC_REFERENCE: "hfv_msgs/msg/Reference",
    TOPIC_COMMAND["velocity"]: "hfv_msgs/msg/VelocityCommand",
    TOPIC_COMMAND["altitude"]: "hfv_msgs/msg/AltitudeCommand",
    TOPIC_EVENTS: "hfv_msgs/msg/Event",
    TOPIC_CLOCK: "rosgraph_msgs/msg/Clock",
}

#: the command message's value field per channel
COMMAND_FIELD = {"velocity": "throttle", "altitude": "elevator"}
#: State fields in the order of the plant's state vector x (model.py)
STATE_X_FIELDS = ("velocity", "altitude", "flight_path_angle", "pitch", "pitch_rate",
                  "eta1", "eta1_dot", "eta2", "eta2_dot")
#: State fields of the sensors' readings, in the order of hfv_plant.sensors.SENSORS
SENSED_FIELDS = ("sensed_specific_force_axial", "sensed_specific_force_normal", "sensed_pitch_rate",
                 "sensed_pitch_acceleration", "sensed_angle_of_attack", "sensed_velocity", "sensed_altitude",
                 "sensed_flight_path_angle", "sensed_pitch")
#: Reference fields in the order of ReferenceSample after (step, t)
REFERENCE_FIELDS = ("velocity", "velocity_dot", "velocity_ddot", "altitude", "altitude_dot",
                    "altitude_ddot", "altitude_dddot", "altitude_ddddot")

#: Depth of the data topics' histories: 100 s at 100 Hz. Deep, so that a slow recorder
#: (RELIABLE) can lag far behind without the plant ever waiting for it or a sample being
#: overwritten before it was acknowledged.
DEPTH = 10000
_DATA = {"history": "keep_last", "depth": DEPTH, "reliability": "reliable", "durability": "transient_local"}
#: The QoS each topic is offered with. TRANSIENT_LOCAL: a late joiner that asks for it gets
#: the history (/hfv/reference is published ahead of need; a recorder restarted after a crash
#: is resent what it missed, hfv_tools.bag_continuation); VOLATILE readers are compatible and
#: get live data only. /clock is offered RELIABLE so that a reliable recorder gets every tick
#: (rclpy's TimeSource, BEST_EFFORT depth 1, is compatible with it).
QOS = {topic: dict(_DATA) for topic in TOPICS}
#: What the controllers read the state with (node_runtime.LIVE_QOS): live data only, so a late
#: or restarted reader answers no old state; the reference is read as offered (its history,
#: published ahead, is what a reader buffers by step).
LIVE = dict(_DATA, durability="volatile")

#: The realtime watchdog through DDS QoS (hfv_runtime.node_runtime.command_qos), on the
#: command topics only: in realtime each controller's writer offers, and the plant's reader
#: requests, a deadline (command_deadline) and AUTOMATIC liveliness with a lease of
#: LIVELINESS_LEASE s. Offered == requested, so they match (a reader's deadline and lease need
#: a writer offering <= them, and AUTOMATIC is the weakest liveliness kind); readers that ask
#: for neither (the recorder, the tools) match any offer. A deadline miss (no command for that
#: long: dead, stopped or silent) is the fault; a lost liveliness says which (the process, its
#: DDS threads included, is gone or stopped). WATCHDOG_PERIODS periods and at least
#: WATCHDOG_MIN s, so that a stall of the machine is a late command, not a fault: tens of ms
#: seen with SCHED_FIFO (docs/graph.md), 317 ms without it under a load average of 15 (a
#: 0.1 s deadline stopped a healthy run there).
WATCHDOG_PERIODS = 10
WATCHDOG_MIN = 0.5
LIVELINESS_LEASE = 0.5


def command_deadline(rate: float, rate_factor: float) -> float:
    """The command topics' deadline in realtime, s of wall time: WATCHDOG_PERIODS wall-clock
    periods of the plant (rate*rate_factor Hz), at least WATCHDOG_MIN."""
    return max(WATCHDOG_PERIODS / (rate * rate_factor), WATCHDOG_MIN)

#: Lines a node prints on stdout for a supervisor (hfv_runtime.node_runtime.report)
READY, DONE, FINISHED, PROGRESS = "HFV_READY", "HFV_DONE", "HFV_FINISHED", "HFV_PROGRESS"
#: The composed process's line for a node it lost (``HFV_LOST <node> <how>``): what a dead
#: child is to run_graph in process mode (hfv_bringup.composed)
LOST = "HFV_LOST"
#: The Foxglove bridge's line with the address it serves, and its default port
FOXGLOVE_URL, FOXGLOVE_PORT = "HFV_FOXGLOVE", 8765
#: What the plant waits for on stdin before its first step when autostart is off
START_WORD = "start"

#: Exit status of run_graph and simulate when the vehicle departed (left the model's
#: envelope or domain): the run is complete up to its last state, its verdict says why.
EXIT_DEPARTED = 3
#: Exit status of run_graph when the run completed, but a channel was flown by the plant's
#: fallback (--on-fault fallback): the bag is complete, the run is no result of that law
EXIT_FALLBACK = 4


def _qos_text(q: dict) -> str:
    return f"{q['reliability'].upper()}, {q['durability'].upper()}, {q['history'].upper()} {q['depth']}"


def external_controller(channel: str, steps: int, rate: float, deadline: float) -> list:
    """What a controller node of your own must do to fly ``channel`` in a run_graph graph
    (run_graph --external prints it; docs/graph.md, "Your own node"): ``steps`` = N, the run's
    last state; ``deadline`` > 0: realtime, the QoS deadline its command writer must offer."""
    topic, field = TOPIC_COMMAND[channel], COMMAND_FIELD[channel]
    offer = _qos_text(QOS[topic]) + (f", deadline <= {deadline:g} s, liveliness AUTOMATIC with a lease <= "
                                     f"{LIVELINESS_LEASE:g} s" if deadline > 0 else "")
    return [
        f"node name: {channel}_controller (the plant keeps only commands whose publisher_gid is a writer that the "
        f"ROS graph attributes to the node of that name)",
        f"subscribe {TOPIC_STATE} [{TOPICS[TOPIC_STATE]}] with {_qos_text(LIVE)}: x_k, one per step k = 0..{steps}",
        f"subscribe {TOPIC_REFERENCE} [{TOPICS[TOPIC_REFERENCE]}] with {_qos_text(QOS[TOPIC_REFERENCE])}: r_k, "
        "published up to 1000 steps ahead of the states: buffer them by step",
        f"publish {topic} [{TOPICS[topic]}] with {offer}",
        f"for each state k < {steps}, once r_k is in: one command with step = k, header.stamp = the state's stamp, "
        f"{field} = your value (the plant applies its limits), law = your law's name (it names your controller in "
        "the bag and the score), publisher_gid = your command writer's GID as lowercase hex (16 bytes: "
        "rmw_get_gid_for_publisher, or endpoint_gid of get_publishers_info_by_topic); the other fields are "
        "diagnostics (0 if you have none)",
        ("lockstep: the plant integrates step k only once your command for step k is in" if deadline <= 0 else
         f"realtime: at {rate:g} Hz of sim time the plant holds your latest command; a missing one is a late_command"),
        f"the last state (step {steps}, or one that departed the envelope) gets no command: then leave "
        "(the recorder waits for your writer to go before it closes the bag)",
        "x_0's throttle_applied and elevator_applied are the trim inputs the vehicle was flying with: start from them",
        f"optional: publish {TOPIC_EVENTS} [{TOPICS[TOPIC_EVENTS]}] with {_qos_text(QOS[TOPIC_EVENTS])} "
        "(kind 'switch', 'info', ...: recorded in the bag)",
    ]
