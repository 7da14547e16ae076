"""A law registered from outside the project's packages (HFV_LAW_MODULES=scorecard_law):
``tbc_twin``, TBC under another name on both channels, so its scorecard against TBC has a
known answer (every paired difference zero) and against HB the mirror of HB's against TBC."""
from hfv_control.laws import register_law
from hfv_control.laws.tbc import TBCAltitude, TBCVelocity


@register_law
class TwinVelocity(TBCVelocity):
    name = "tbc_twin"


@register_law
class TwinAltitude(TBCAltitude):
    name = "tbc_twin"
