"""`python scripts/laws.py`: every known law, its channel, gains (default, allowed values,
meaning), gain sets and where it came from (built-in, an entry point, HFV_LAW_MODULES).

``catalog()`` is the data (also ``--json``), ``format_catalog`` the text.
"""
from __future__ import annotations

import argparse
import json
import sys

from .base import CHANNELS, ENTRY_POINT_GROUP, LAW_MODULES_VARIABLE, LawPluginError


def catalog() -> list:
    """One dict per law: channel, name, origin, summary, gains {name: {default, allowed, doc}}, gain_sets."""
    from . import available_laws, law_class, law_origin

    out = []
    for ch in CHANNELS:
        for name in available_laws(ch):
            cls = law_class(ch, name)
            out.append({
                "channel": ch, "name": name, "origin": law_origin(ch, name), "class": f"{cls.__module__}.{cls.__qualname__}",
                "summary": " ".join((cls.__doc__ or "").strip().split("\n\n")[0].split()),
                "gains": {g: {"default": gain.default, "allowed": gain.describe(), "doc": gain.doc}
                          for g, gain in sorted(cls.GAINS.items())},
                "gain_sets": {s: dict(v) for s, v in sorted(cls.GAIN_SETS.items())},
            })
    return out


def format_catalog(entries: list) -> str:
    lines = []
    for e in entries:
        lines.append(f"{e['channel']} law '{e['name']}'  [{e['origin']}]  {e['class']}")
        if e["summary"]:
            lines.append(f"    {e['summary']}")
        width = max((len(g) for g in e["gains"]), default=0)
        for g, d in e["gains"].items():
            lines.append(f"    {g:<{width}}  default {d['default']!r:<22} allowed {d['allowed']:<14} {d['doc']}")
        for s, values in e["gain_sets"].items():
            lines.append(f"    gain set '{s}': " + ", ".join(f"{k} = {v!r}" for k, v in sorted(values.items())))
        lines.append("")
    lines.append(f"Plug-ins: entry points of group '{ENTRY_POINT_GROUP}' of installed distributions, or modules "
                 f"named in {LAW_MODULES_VARIABLE} (docs/controllers.md, 'Your own law').")
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="laws.py", description=__doc__.split("\n\n")[0])
    p.add_argument("--json", action="store_true", help="the catalogue as JSON")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        entries = catalog()
    except LawPluginError as exc:
        print(f"laws.py: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(entries, indent=1) if args.json else format_catalog(entries))
    return 0


if __name__ == "__main__":
    sys.exit(main())
