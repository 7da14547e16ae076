"""The controller node's `law` parameter through the standard parameter services."""
import os
import subprocess
import sys

from ros.support import require_ros, ros_env


def test_unknown_law_is_rejected_with_the_reason_and_a_known_one_accepted():
    require_ros()
    import rclpy
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import GetParameters, SetParameters
    from rclpy.executors import SingleThreadedExecutor

    env = ros_env()
    node_proc = subprocess.Popen([sys.executable, "-m", "hfv_control.velocity_controller_node"], env=env,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    ctx = rclpy.Context()
    old = os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE")
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    rclpy.init(context=ctx, domain_id=int(env["ROS_DOMAIN_ID"]))
    try:
        node = rclpy.create_node("test_law_param", context=ctx)
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        set_client = node.create_client(SetParameters, "/velocity_controller/set_parameters")
        get_client = node.create_client(GetParameters, "/velocity_controller/get_parameters")
        assert set_client.wait_for_service(timeout_sec=30), node_proc.stderr.read() if node_proc.poll() else ""

        def call(client, request):
            future = client.call_async(request)
            ex.spin_until_future_complete(future, timeout_sec=10)
            assert future.done()
            return future.result()

        def set_law(name):
            value = ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=name)
            return call(set_client, SetParameters.Request(parameters=[Parameter(name="law", value=value)])).results[0]

        def get_law():
            return call(get_client, GetParameters.Request(names=["law"])).values[0].string_value

        bad = set_law("nosuch")
        assert not bad.successful
        assert bad.reason == "unknown velocity law 'nosuch'; available: bound, hb, hb_oracle, tbc, tbc_oracle"
        assert get_law() == "hb"
        good = set_law("tbc")
        assert good.successful
        assert get_law() == "tbc"
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
        if old is None:
            os.environ.pop("ROS_AUTOMATIC_DISCOVERY_RANGE", None)
        else:
            os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = old
        node_proc.send_signal(2)
        try:
            node_proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            node_proc.kill()
            node_proc.communicate()
    assert node_proc.returncode == 0
