"""``floatroad-sim derive``: regenerate (or check) the generated element code.

Imports sympy and ``derive`` only when run; the rest of the runtime never does.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from floatroad_runtime.errors import InputError


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("derive", help="re-derive the equations and regenerate generated/",
                       description="Derive element matrices with sympy (Lagrange, cross-checked "
                       "against the displacement method) and render the NumPy and CasADi "
                       "modules from templates/.")
    p.add_argument("--schematization", metavar="NAME", action="append",
                   help="only this schematization (repeatable); default all")
    p.add_argument("--check", action="store_true",
                   help="do not write; exit 1 naming every stale or missing generated file")
    p.add_argument("--out", metavar="DIR", type=Path, help="output folder (default generated/)")
    p.add_argument("--no-cross-check", action="store_true",
                   help="skip the Lagrange vs displacement-method comparison")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from derive import codegen
    from derive.crosscheck import assert_derivations_agree
    from derive.schematizations import SCHEMATIZATIONS

    names = args.schematization
    for name in names or []:
        if name not in SCHEMATIZATIONS:
            raise InputError("--schematization", name, f"one of {', '.join(SCHEMATIZATIONS)}")
    if not args.no_cross_check:
        for name in names or sorted(SCHEMATIZATIONS):
            assert_derivations_agree(SCHEMATIZATIONS[name])
    if args.check:
        stale = codegen.stale_files(args.out, names)
        for path in stale:
            print(f"stale: {path} (run: floatroad-sim derive)", file=sys.stderr)
        if stale:
            return 1
        print("generated code is up to date")
        return 0
    for path in codegen.generate_all(args.out, names):
        print(f"wrote {path}")
    return 0
