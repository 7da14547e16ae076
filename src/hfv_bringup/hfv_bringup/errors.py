"""The one error type of hfv_bringup's supervisor."""


class GraphError(RuntimeError):
    """A run that cannot start or did not complete, with the reason (one line for the user)."""
