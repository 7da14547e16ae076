"""What run_graph prints: the progress line, the end-of-run summary and the score."""
from __future__ import annotations

import sys
import time
from pathlib import Path

class Progress:
    """One status line while flying: sim time and real-time factor."""

    def __init__(self, duration: float, quiet: bool):
        self.duration = duration
        self.quiet = quiet
        self.tty = sys.stderr.isatty()
        self.last_print = 0.0

    def __call__(self, p: dict):
        if self.quiet:
            return
        text = f"  t = {p['sim_time']:7.2f} / {self.duration:g} s   {p['rtf']:6.1f}x real time"
        if self.tty:
            print("\r" + text, end="", file=sys.stderr, flush=True)
        elif time.monotonic() - self.last_print > 2.0:
            self.last_print = time.monotonic()
            print(text, file=sys.stderr, flush=True)

    def end(self):
        if self.tty and not self.quiet:
            print(file=sys.stderr)


def load_scorer() -> None:
    """Import the scorer and build its typestore (while the nodes stop: it costs a fraction of a second)."""
    from hfv_tools.bag_io import typestore
    from hfv_tools import score  # noqa: F401

    typestore()


def print_score(bag: Path) -> None:
    from hfv_tools.bag_io import BagError
    from hfv_tools.score import format_single, score_bag

    try:
        print(format_single(score_bag(bag)))
    except BagError as exc:
        print(f"run_graph: cannot score the bag: {exc}", file=sys.stderr)
