"""An altitude controller of your own, outside the project: rclpy and hfv_msgs only.

The shape a C++ (rclcpp) author copies. Fly it with run_graph:
    python scripts/run_graph.py --external altitude      # prints the domain and the contract
    <the printed environment> python examples/external_controller/altitude_controller.py \
        --ros-args -p rate:=100.0 -p duration:=100.0
Law: the cascade h -> gamma -> theta -> Q of examples/hfv_example_laws (PI on gamma), written out.
"""
import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from hfv_msgs.msg import AltitudeCommand, Reference, State

K_H, K_GAMMA, K_GAMMA_I, K_THETA, K_Q, GAMMA_MAX = 0.3, 6.0, 5.0, 10.0, 2.0, 0.0873


def qos(durability):
    return QoSProfile(depth=10000, reliability=ReliabilityPolicy.RELIABLE, durability=durability)


class AltitudeController(Node):
    def __init__(self):
        super().__init__("altitude_controller")   # the plant trusts commands of this node only
        rate = self.declare_parameter("rate", 100.0).value
        self.dt = 1.0 / rate
        self.last = round(self.declare_parameter("duration", 100.0).value * rate)   # x_N: no command
        self.states, self.refs = {}, {}
        self.theta_i = self.de0 = None
        self.gid = ""
        self.pub = self.create_publisher(AltitudeCommand, "/hfv/altitude/command",
                                         qos(DurabilityPolicy.TRANSIENT_LOCAL))
        self.create_subscription(State, "/hfv/state", self.on_state, qos(DurabilityPolicy.VOLATILE))
        self.create_subscription(Reference, "/hfv/reference", self.on_ref, qos(DurabilityPolicy.TRANSIENT_LOCAL))
        self.done = False

    def on_state(self, msg):
        if msg.step >= self.last:   # the run's last state: leave once our commands are acknowledged
            self.pub.wait_for_all_acked()
            self.done = True
            return
        self.states[msg.step] = msg
        self.answer()

    def on_ref(self, msg):
        self.refs[msg.step] = msg
        self.answer()

    def answer(self):
        for k in sorted(k for k in self.states if k in self.refs):
            x, r = self.states.pop(k), self.refs.pop(k)
            gamma_c = max(-GAMMA_MAX, min(GAMMA_MAX, (r.altitude_dot + K_H * (r.altitude - x.altitude)) / x.velocity))
            e = gamma_c - x.flight_path_angle
            if self.theta_i is None:   # the first state: take over from the trim it was flying with
                self.theta_i = x.pitch - K_GAMMA * e
                self.de0 = x.elevator_applied - K_Q * x.pitch_rate
            theta_c = self.theta_i + K_GAMMA * e
            de = self.de0 + K_THETA * (x.pitch - theta_c) + K_Q * x.pitch_rate
            if -0.349 < de < 0.349 or (de >= 0.349) == (e > 0):   # anti-windup: not pushing into a limit
                self.theta_i += K_GAMMA_I * e * self.dt
            cmd = AltitudeCommand(step=k, elevator=de, law="example_pid", tracking_error=x.altitude - r.altitude,
                                  flight_path_error=-e, flight_path_command=gamma_c)
            cmd.header.stamp = x.header.stamp
            cmd.publisher_gid = self.gid or self.own_gid()
            self.pub.publish(cmd)

    def own_gid(self):
        """Our command writer's GID, as the plant reads it from the ROS graph (hex)."""
        infos = self.get_publishers_info_by_topic("/hfv/altitude/command")
        self.gid = next((bytes(i.endpoint_gid).hex() for i in infos if i.node_name == self.get_name()), "")
        return self.gid


def main():
    rclpy.init()
    node = AltitudeController()
    while rclpy.ok() and not node.done:
        rclpy.spin_once(node, timeout_sec=0.1)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
