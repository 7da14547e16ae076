"""The `velocity_controller` node: the velocity channel's law (see controller_node for the contract)."""
from hfv_control.controller_node import ControllerNode
from hfv_runtime import node_runtime


class VelocityControllerNode(ControllerNode):
    channel = "velocity"


def main(args=None) -> int:
    return node_runtime.main([VelocityControllerNode], args)


if __name__ == "__main__":
    node_runtime.exit_process(main())
