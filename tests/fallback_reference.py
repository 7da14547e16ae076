"""The plant's fallback rule written out from docs/faults.md, independently of hfv_plant.loop:
the commands it gives over a sequence of states (a simulated run's, or a bag's)."""
import math


def fallback_commands(states, trim_x, trim_u: float, gain: dict, held: int, last: float, blend_steps: int,
                      dt: float, limits=(-math.inf, math.inf)) -> list:
    """u_j = u* - K (x_j - x*) - Ki z_j + b_j for the states x_step0.. given, z_j = dt * the sum of
    the held errors before j (a step whose command was beyond a limit, with an error pushing
    it further out, adds nothing), b_j = (last - u_0 feedback) fading linearly over blend_steps."""
    K, Ki = gain["state"], gain["integral"]

    def feedback(x, z):
        return trim_u - sum(k * (x[i] - trim_x[i]) for i, k in enumerate(K)) - Ki * z

    offset = last - feedback(states[0], 0.0)
    out, z = [], 0.0
    for n, x in enumerate(states):
        u = feedback(x, z) + offset * max(0.0, 1.0 - n / blend_steps)
        out.append(u)
        e = x[held] - trim_x[held]
        if not ((u > limits[1] and -Ki * e > 0) or (u < limits[0] and -Ki * e < 0)):
            z += e * dt
    return out
