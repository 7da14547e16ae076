"""The `reference` node: publishes r_k on /hfv/reference from the scenario, ahead of need.

It keeps the reference off the critical path: once its subscribers have matched it
publishes steps 0..window-1 at once, and then, as the sim time advances, keeps ``window``
steps ahead of the plant (controllers buffer references by step). The topic is TRANSIENT_LOCAL,
so a controller that joins late still receives what was sent before it matched.
Samples are ReferenceGenerator(scenario).sample(k, k*dt), exactly the offline simulator's.
"""
from __future__ import annotations

from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from hfv_msgs.msg import Reference
from hfv_control.reference import ReferenceGenerator
from hfv_control.run_parameters import declare_run
from hfv_runtime import node_runtime as rt
from hfv_runtime.contract import REFERENCE_FIELDS

READY_PERIOD = 0.005
#: Wall-clock period of the look at the sim time. Polling the node's clock (which follows
#: /clock) instead of a /clock subscription of its own spares this process a wake-up per
#: plant step; at 100 Hz and 20x real time 20 ms is 40 steps, well inside the window.
REFILL_PERIOD = 0.02


class ReferenceNode(Node):
    def __init__(self, **kwargs):
        kwargs["parameter_overrides"] = rt.sim_time_overrides(kwargs.get("parameter_overrides"))
        super().__init__("reference", **kwargs)
        run = declare_run(self)
        self.window = int(self.declare_parameter("window", 1000).value)
        rec = 1 if self.declare_parameter("expect_recorder", True).value else 0
        if self.window < 1:
            raise ValueError(f"reference: window must be >= 1 step, got {self.window}")
        self.dt = run.dt
        self.last = run.steps
        self.generator = ReferenceGenerator(run.scenario)
        self.next = 0
        self.pub = self.create_publisher(Reference, rt.TOPIC_REFERENCE, rt.REFERENCE_QOS)
        self.readiness = rt.Readiness(self)
        self.readiness.expect(self.pub, 2 + rec)
        self._ready_timer = self.create_timer(READY_PERIOD, self._poll_ready,
                                              clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _poll_ready(self):
        if self.readiness.check():
            self.destroy_timer(self._ready_timer)
            self._publish_until(self.window - 1)
            self._refill_timer = self.create_timer(REFILL_PERIOD, self._refill,
                                                   clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _refill(self):
        """Top up to ``window`` steps ahead of the sim time (this node's clock follows /clock).

        Small, frequent top-ups: a burst of hundreds of references would hold up the
        controllers' next state by milliseconds (a late command in realtime mode).
        """
        step = round(self.get_clock().now().nanoseconds * 1e-9 / self.dt)
        self._publish_until(step + self.window)

    def _publish_until(self, last: int):
        """Publish r_next .. r_min(last, final step)."""
        dt = self.dt
        for k in range(self.next, min(last, self.last) + 1):
            r = self.generator.sample(k, k * dt)
            m = Reference()
            rt.set_step_stamp(m.header.stamp, k, dt)
            m.step = k
            for name, value in zip(REFERENCE_FIELDS, r[2:]):
                setattr(m, name, value)
            self.pub.publish(m)
            self.next = k + 1

    def finish(self):
        rt.wait_acked([self.pub])


def main(args=None) -> int:
    return rt.main([ReferenceNode], args)


if __name__ == "__main__":
    rt.exit_process(main())
