"""``etaxi reproduce TARGET``: set the project's numbers beside the thesis's.

Each target is a function ``run(out_dir: pathlib.Path) -> None`` in the layer that owns it;
this table is the one place that lists them.
"""

from __future__ import annotations

import argparse
import importlib
from pathlib import Path

#: target -> (module, function, description)
TARGETS: dict[str, tuple[str, str, str]] = {
    "ch5": (
        "etaxi_cosim.profile.reproduce",
        "run",
        "Table 5.3 cases T/C/HT/HC, the 5.5.3 minimum-time examples, Figures 5.4/5.5/5.8/5.14",
    ),
    "thermal": (
        "etaxi_cosim.onboard.reproduce",
        "run",
        "section 7.3: ETS motor overheating on the EDDF taxi-out, lambda_A, method 3b",
    ),
    "ch7": (
        "etaxi_cosim.fleet.reproduce",
        "run",
        "section 7.5: LH908 FRA-LHR and X32259 LPA-FRA, Tables 7.4 and 7.8-7.10",
    ),
}


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "target",
        choices=sorted(TARGETS),
        help="; ".join(f"{k}: {v[2]}" for k, v in TARGETS.items()),
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="output folder (default: reports/TARGET); nothing is written outside it",
    )


def run(args: argparse.Namespace) -> int:
    module_name, func, _ = TARGETS[args.target]
    out = args.out or Path("reports") / args.target
    out.mkdir(parents=True, exist_ok=True)
    getattr(importlib.import_module(module_name), func)(out)
    print(f"wrote {out}/")
    return 0
