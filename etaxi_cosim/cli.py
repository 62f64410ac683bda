"""The ``etaxi`` command line.

Each subcommand lives in the module of the layer it drives; this module only dispatches.
A subcommand module provides ``configure(parser)`` (adds its options, with help text for
every one) and ``run(args) -> int``. Heavy imports (cvxpy, libsumo) belong inside ``run`` so
that ``etaxi --help`` stays fast.

Errors the user can fix (:class:`~etaxi_cosim.errors.EtaxiError`) are printed as one line
naming what is wrong and where, with exit status 2; anything else is a bug and keeps its
traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from . import __version__
from .errors import EtaxiError

#: subcommand -> (module, one-line help). The order is the order of ``etaxi --help``.
COMMANDS: dict[str, tuple[str, str]] = {
    "day": (
        "etaxi_cosim.day_cli",
        "run an airport day: traffic, ETS profiles, onboard simulation, fleet report (ch. 7)",
    ),
    "sweep": (
        "etaxi_cosim.sweep",
        "scenario sweeps: many days (ETS share x variant x seed x airport) locally or on Dask",
    ),
    "traffic": ("etaxi_cosim.traffic.cli", "move a daily schedule through an airport in SUMO"),
    "schedule": ("etaxi_cosim.traffic.schedule_cli", "generate or check a daily schedule"),
    "net": ("etaxi_cosim.traffic.net_cli", "build and inspect SUMO airport networks"),
    "route": ("etaxi_cosim.traffic.route_cli", "shortest or named taxi routes on an airport"),
    "profile": (
        "etaxi_cosim.profile.cli",
        "energetically optimal ETS speed/torque profile along a route (ch. 5)",
    ),
    "taxi": (
        "etaxi_cosim.onboard.cli",
        "simulate an aircraft taxiing a profile: fuel, emissions, motor temperatures (ch. 3, 4, 6)",
    ),
    "reproduce": ("etaxi_cosim.reproduce", "reproduce the thesis's results (ch5, thermal, ch7)"),
}


def build_parser(commands: dict[str, tuple[str, str]] | None = None) -> argparse.ArgumentParser:
    """The argument parser, with one subparser per available subcommand."""
    parser = argparse.ArgumentParser(
        prog="etaxi",
        description=(
            "etaxi-cosim: what on-board electric taxiing buys an airline or an airport. "
            "Run 'etaxi COMMAND --help' for the options of each command."
        ),
    )
    parser.add_argument("--version", action="version", version=f"etaxi-cosim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, (module_name, help_text) in (commands or COMMANDS).items():
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if exc.name and module_name.startswith(exc.name):
                continue  # layer not installed in this build
            raise
        p = sub.add_parser(name, help=help_text, description=help_text)
        module.configure(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``etaxi`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args._run(args) or 0)
    except EtaxiError as exc:
        print(f"etaxi {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"etaxi {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
