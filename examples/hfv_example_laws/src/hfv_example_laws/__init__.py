"""Example hfv-ros law plug-in: ``pid`` on both channels (hfv_example_laws.pid)."""
