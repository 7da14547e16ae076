"""The verdict's tables per family, in Markdown, from the family reports (claims.family_report,
as JSON: {study: report}) and the claims table of the held-out study (claims.claims).

Each function is a pure function of those dicts, so a page's numbers are the JSON's: the
verdict command (hfv_campaign.verdict) writes the JSON, then these tables, into generated
pages and into the marked blocks of hand-written ones (``rewrite``); tests/test_verdict.py
renders the committed JSON again and finds the committed pages.

Every law and measure comes from the reports (the laws the rows fly, their oracle versions,
the measures the bound has), none from a list here.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

from .claims import MEASURES, METRICS, SHORT, SPLIT, comparison_table, table

#: the marked block of a hand-written page: ``<!-- verdict: NAME -->`` ... ``<!-- /verdict: NAME -->``
BEGIN, END = "<!-- verdict: {} -->", "<!-- /verdict: {} -->"
#: the tracking errors (claim C1's measures): the summary's paired gaps
TRACKING = [m for m, _ in METRICS["C1"]]
_BLOCK = re.compile(r"<!-- verdict: ([\w-]+) -->\n.*?<!-- /verdict: \1 -->", re.S)


def _g(report: dict) -> str:
    """The flyable group when the rows have it, else all draws."""
    return SPLIT if SPLIT in report["draws"] else "all"


def _pct(k: int, n: int) -> str:
    return f"{100.0 * k / n:.0f} % ({k}/{n})" if n else "-"


def _num(v) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:+.3g}"


def _p(p: float) -> str:
    return f"p {p:.1g}"


def _pairs(by: dict, only=None) -> str:
    """Paired medians law - base of the measures (``only`` those) of one compare group, with their pairs and p."""
    ms = {k: m for k, m in by["measures"].items() if only is None or k in only}
    if not ms:
        return "-"
    pairs = {m["pairs"] for m in ms.values()}
    return ", ".join(f"{SHORT.get(k, k)} {_num(m['diff']['median'])} ({_p(m['p_wilcoxon'])})" for k, m in ms.items()) \
        + f"; {'/'.join(map(str, sorted(pairs)))} pairs"


def _bounded_of(report: dict, group: str, law: str) -> str:
    c = report["bounded"][group][law]
    return _pct(c["bounded"], c["runs"])


def heading(study: str, report: dict) -> str:
    return f"{report['family']} (`{study}`)"


def allows_table(reports: dict) -> str:
    """Per family: its draws, the flyable ones, the screen's reading."""
    lines = ["| family (study) | draws | flyable (the bound keeps them bounded) | within authority (the screen) "
             "| flyable beyond authority | flown |", "|---|---|---|---|---|---|"]
    for study, r in reports.items():
        n, f = r["draws"]["all"], r["draws"].get(SPLIT)
        within = r["within_authority"]
        beyond = f - within.get(SPLIT, 0) if f is not None else None
        lines.append(f"| {heading(study, r)} | {n} | {_pct(f, n) if f is not None else '-'} | {_pct(within['all'], n)} "
                     f"| {beyond if beyond is not None else '-'} | {r.get('flown', '-')} |")
    return "\n".join(lines)


def laws_table(reports: dict) -> str:
    """Per family and law: bounded on flyable and all draws, the gap to its oracle and to the bound."""
    lines = ["| family | law | bounded, flyable draws | bounded, all draws | its oracle, flyable draws: bounded; "
             "only the oracle / only the law (sign test) | law − oracle, flyable draws: paired medians | "
             "law − bound, flyable draws: bounded short of the bound; paired medians |", "|---" * 7 + "|"]
    for study, r in reports.items():
        g = _g(r)
        for law in r["laws"]:
            o = r["oracle"].get(law)
            if o:
                ob = o["compare"][g]["bounded"]
                oracle = (f"{_bounded_of(r, g, o['oracle'])}; {ob['only_' + o['oracle'] + '_bounded']} / "
                          f"{ob['only_' + law + '_bounded']} ({_p(ob['p_sign'])})")
                gap = _pairs(o["compare"][g], TRACKING)
            else:
                oracle = gap = "-"
            b = r["bound"].get(law)
            bound = f"{b[g]['bounded']['only_' + r['bound_law'] + '_bounded']} short; {_pairs(b[g])}" if b else "-"
            lines.append(f"| {heading(study, r)} | `{law}` | {_bounded_of(r, g, law)} | {_bounded_of(r, 'all', law)} "
                         f"| {oracle} | {gap} | {bound} |")
    return "\n".join(lines)


def _claim_cell(c: dict, pair: list) -> str:
    a, b = pair
    parts = [f"{SHORT.get(m['metric'], m['metric'])} {_num(m['diff']['median'])} ({m['diff'][a + '_smaller']:.0%} "
             f"{a} smaller, {_p(m['p_wilcoxon'])})" if m["pairs"] else f"{SHORT.get(m['metric'], m['metric'])} -"
             for m in c["measures"].values()]
    pairs = {m["pairs"] for m in c["measures"].values()}
    text = f"**{c['verdict']}**: " + ", ".join(parts) + f"; {'/'.join(map(str, sorted(pairs)))} pairs"
    if "bounded" in c:
        bc = c["bounded"]
        text += (f"; bounded {a} {bc['bounded'][a]:.0%}, {b} {bc['bounded'][b]:.0%} (only {a} {bc['only_' + a + '_bounded']}, "
                 f"only {b} {bc['only_' + b + '_bounded']}, {_p(bc['p_sign'])})")
    return text


def claims_table(reports: dict) -> str:
    """Claims C1, C4, C5 per family, all draws and flyable draws side by side (paired medians law − baseline)."""
    lines = ["| claim | family | all draws | flyable draws |", "|---|---|---|---|"]
    with_claims = {s: r for s, r in reports.items() if r["claims"]}
    for i, claim in enumerate(("C1", "C4", "C5")):
        for study, r in with_claims.items():
            cells = [_claim_cell(r["claims"][g][i], r["pair"]) if g in r["claims"] else "-" for g in ("all", SPLIT)]
            title = f"{claim} {r['claims']['all'][i]['title']}"
            lines.append(f"| {title} | {heading(study, r)} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


def _short_verdict(c: dict) -> str:
    return c["verdict"].replace("holds only for ", "only ")


def readme_table(reports: dict, heldout_claims: list) -> str:
    """The front page's: per family, each law's bounded share of the flyable draws (its oracle's
    beside it), and the claims' verdicts there; C2 and C3 (not per family) below."""
    laws = [law for law in dict.fromkeys(x for r in reports.values() for x in r["laws"])
            if not any(law == o["oracle"] for r in reports.values() for o in r["oracle"].values())]
    lines = ["| family | flyable | " + " | ".join(f"`{law}`" for law in laws)
             + " | C1 | C4 | C5 |", "|---" * (5 + len(laws)) + "|"]
    for study, r in reports.items():
        g = _g(r)
        cells = []
        for law in laws:
            if law not in r["laws"]:
                cells.append("-")
                continue
            c = r["bounded"][g][law]
            o = r["oracle"].get(law)
            oc = r["bounded"][g][o["oracle"]] if o else None
            cells.append(f"{100.0 * c['bounded'] / c['runs']:.0f} %"
                         + (f" (oracle {100.0 * oc['bounded'] / oc['runs']:.0f} %)" if oc else ""))
        claims = [_short_verdict(c) for c in r["claims"].get(g, [])] or ["-"] * 3
        f, n = r["draws"].get(SPLIT), r["draws"]["all"]
        lines.append(f"| {heading(study, r)} | {_pct(f, n) if f is not None else '-'} | " + " | ".join(cells)
                     + " | " + " | ".join(claims) + " |")
    lines += ["", "Where both keep the vehicle bounded (flyable draws), each law's RMS errors under uncertainty "
              "minus its oracle's / minus the bound's (paired medians, V in ft/s, h in ft):", "",
              "| family | " + " | ".join(f"`{law}`" for law in laws) + " |", "|---" * (1 + len(laws)) + "|"]
    for study, r in reports.items():
        lines.append(f"| {heading(study, r)} | " + " | ".join(_gaps(r, law) for law in laws) + " |")
    rest = [c for c in heldout_claims if c["claim"] in ("C2", "C3")]
    if rest:
        lines += [""] + [f"{c['claim']} ({c['title']}): **{c['verdict']}**." for c in rest]
    return "\n".join(lines)


def _gaps(r: dict, law: str) -> str:
    """A law's paired median tracking gaps to its oracle and to the bound, one cell."""
    if law not in r["laws"]:
        return "-"
    g, o, b = _g(r), r["oracle"].get(law), r["bound"].get(law)
    cells = []
    for m in TRACKING:
        vo = _num(o["compare"][g]["measures"][m]["diff"]["median"]) if o else "-"
        vb = _num(b[g]["measures"][m]["diff"]["median"]) if b and m in b[g]["measures"] else "-"
        cells.append(f"{SHORT[m].split()[0]} {vo} / {vb}")
    return ", ".join(cells)


def findings(reports: dict) -> str:
    """One generated sentence per family: what it allows, each law against its oracle, the claims."""
    out = []
    for study, r in reports.items():
        g = _g(r)
        n, f = r["draws"]["all"], r["draws"].get(SPLIT)
        text = f"* **{heading(study, r)}**: "
        text += f"{f} of {n} draws flyable. On them, " if f is not None else f"{n} draws. "
        said = []
        for law in r["laws"]:
            if any(law == o["oracle"] for o in r["oracle"].values()):
                continue
            c = r["bounded"][g][law]
            o = r["oracle"].get(law)
            part = f"`{law}` keeps {c['bounded']} bounded"
            if o:
                part += f" (its oracle {r['bounded'][g][o['oracle']]['bounded']})"
            said.append(part)
        text += "; ".join(said) + "."
        if r["claims"].get(g):
            text += " " + ", ".join(f"{c['claim']} {c['verdict']}" for c in r["claims"][g]) + f" ({g} draws)."
        out.append(text)
    return "\n".join(out)


def full_page(reports: dict, heldout_claims: list, command: str) -> str:
    """docs/claims_table.md: the held-out claims table C1-C5, then per family every comparison
    in full (medians, IQRs, paired tests), all draws and flyable draws side by side."""
    lines = ["# The claims table", "",
             f"Written by `{command}` (hfv_campaign.verdict) from docs/claims.json and docs/claims_families.json; "
             "do not edit. How to read it: [the verdict](verdict.md).", "",
             "## C1-C5 on the held-out draws (`heldout`)", "", table(heldout_claims, command).rsplit("\n\n", 1)[0], ""]
    for study, r in reports.items():
        lines += [f"## {heading(study, r)}", "", f"{r['draws']['all']} draws, {r['draws'].get(SPLIT, '-')} flyable; "
                  f"laws: {', '.join(f'`{x}`' for x in r['laws'])}.", ""]
        if r["claims"]:
            a, b = r["pair"]
            lines += [f"### The claims ({a} against {b})", "", "| claim | all draws | flyable draws |", "|---|---|---|"]
            for i, c in enumerate(r["claims"]["all"]):
                lines.append(f"| {c['claim']} {c['title']} | " + " | ".join(
                    _claim_cell(r["claims"][grp][i], r["pair"]) if grp in r["claims"] else "-" for grp in ("all", SPLIT))
                    + " |")
            lines.append("")
        for law, o in r["oracle"].items():
            lines += [f"### `{law}` against its oracle `{o['oracle']}`", ""]
            lines += comparison_table(o["compare"], law, o["oracle"], MEASURES) + [""]
        for law, b in r["bound"].items():
            lines += [f"### `{law}` against the bound", ""]
            lines += comparison_table(b, law, r["bound_law"], {m: MEASURES[m] for m in b["all"]["measures"]}) + [""]
    return "\n".join(lines)


def blocks(reports: dict, heldout_claims: list, command: str) -> dict:
    """name -> Markdown of every block a page may mark."""
    return {"allows": allows_table(reports), "laws": laws_table(reports), "claims": claims_table(reports),
            "readme": readme_table(reports, heldout_claims), "findings": findings(reports),
            "heldout": table(heldout_claims, command) if heldout_claims else "(no `heldout` study flown)"}


def rewrite(path: Path, generated: dict) -> bool:
    """Fill every marked block of the page at ``path`` with its generated text; True if it changed.
    A block of an unknown name is an error (its page would go stale unnoticed)."""
    text = Path(path).read_text()

    def fill(m):
        name = m.group(1)
        if name not in generated:
            raise ValueError(f"{path}: unknown verdict block '{name}'; known: {', '.join(generated)}")
        return f"{BEGIN.format(name)}\n{generated[name]}\n{END.format(name)}"

    new = _BLOCK.sub(fill, text)
    if new != text:
        Path(path).write_text(new)
    return new != text
