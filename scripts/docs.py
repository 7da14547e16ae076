#!/usr/bin/env python3
"""The documentation site: python scripts/docs.py generate | build | serve | check.

generate: write the reference pages from the code (docs/reference/); build: generate, then
build the site with mkdocs in strict mode (any warning fails) into site/ (ignored by git);
serve: the same, live at http://127.0.0.1:8000; check: fail if a generated page is stale
(what tests/test_docs.py asserts), without writing. The logic is scripts/_docsite.py.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

import argparse  # noqa: E402

import _docsite  # noqa: E402


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="docs.py", description="Generate the reference pages, build or serve the site.")
    p.add_argument("command", choices=("generate", "build", "serve", "check"),
                   help="generate the pages; build the site (strict) into site/; serve it live; check for stale pages")
    p.add_argument("--dev-addr", metavar="IP:PORT", default="127.0.0.1:8000", help="serve: the address")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "check":
        stale = _docsite.stale()
        for path in stale:
            print(f"docs.py: stale generated page docs/{path}: run python scripts/docs.py generate", file=sys.stderr)
        return 1 if stale else 0
    for path in _docsite.write():
        print(f"docs.py: wrote docs/{path}")
    if args.command == "generate":
        return 0
    if args.command == "serve":
        return _docsite.mkdocs("serve", "--dev-addr", args.dev_addr).returncode
    done = _docsite.mkdocs("build")
    problems = _docsite.warnings(done.stderr + done.stdout)
    for line in problems:
        print(line, file=sys.stderr)
    if done.returncode != 0 or problems:
        print(f"docs.py: the build failed (exit {done.returncode}, {len(problems)} warning(s))", file=sys.stderr)
        if not problems:
            print(done.stderr[-3000:], file=sys.stderr)
        return 1
    print(f"docs.py: built the site into {_docsite.SITE.relative_to(_docsite.ROOT)}/ (open site/index.html)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
