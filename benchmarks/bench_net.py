"""Airport network timings: conversion (import + netconvert), validation, route queries.

Builds each shipped airport from the shared FlightGear data into a temporary folder (skipped
where the data is absent), separating the time netconvert itself takes, then validates the
shipped networks and times shortest and named routes. The machine is shared with other
engineers' jobs: figures vary with their load; run twice and take the lower.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

from etaxi_cosim.params import REPO_ROOT
from etaxi_cosim.traffic import netbuild
from etaxi_cosim.traffic.metadata import load_metadata
from etaxi_cosim.traffic.routes import RouteNetwork
from etaxi_cosim.traffic.validate import validate_network

AIRPORTS = ("EDDF", "EHAM", "EGLL", "GCLP")


def shared_data() -> Path | None:
    env = os.environ.get("ETAXI_SHARED_DATA")
    for c in ([Path(env)] if env else []) + [REPO_ROOT.parent / "shared" / "data"]:
        if (c / "groundnets").is_dir():
            return c
    return None


def main() -> int:
    data = shared_data()
    if data is None:
        print("shared data not found: skipping the conversion timings")
    else:
        spent = {"netconvert": 0.0}
        original = netbuild.run_netconvert

        def timed_netconvert(*a, **k):
            t0 = time.perf_counter()
            try:
                return original(*a, **k)
            finally:
                spent["netconvert"] += time.perf_counter() - t0

        netbuild.run_netconvert = timed_netconvert
        with tempfile.TemporaryDirectory() as tmp:
            for icao in AIRPORTS:
                spent["netconvert"] = 0.0
                t0 = time.perf_counter()
                meta = netbuild.build_network(
                    data / "groundnets" / f"{icao}.groundnet.xml",
                    icao,
                    Path(tmp) / icao,
                    thresholds_path=data / "thresholds" / f"{icao}.threshold.xml",
                    config_path=REPO_ROOT / "sumo_nets" / icao / "airport.toml",
                )
                total = time.perf_counter() - t0
                print(
                    f"build {icao}: {total:6.2f} s total, netconvert {spent['netconvert']:5.2f} s "
                    f"({len(meta.edges)} edges, {len(meta.stands)} stands)"
                )
        netbuild.run_netconvert = original
    for icao in AIRPORTS:
        t0 = time.perf_counter()
        meta = load_metadata(icao)
        rn = RouteNetwork(meta)
        t_load = time.perf_counter() - t0
        t0 = time.perf_counter()
        report = validate_network(meta, rn)
        t_val = time.perf_counter() - t0
        stands = sorted(meta.stands)
        d = meta.runways_in_use.departure[0]
        a = meta.runways_in_use.arrival[0]
        t0 = time.perf_counter()
        for s in stands:
            rn.shortest(s, d)
            rn.shortest(a, s)
        t_routes = (time.perf_counter() - t0) / (2 * len(stands))
        print(
            f"{icao}: load {t_load * 1e3:6.1f} ms, validate {t_val * 1e3:6.1f} ms "
            f"({'ok' if report.ok else 'PROBLEMS'}), shortest route {t_routes * 1e3:5.2f} ms "
            f"(mean over {2 * len(stands)})"
        )
    rn = RouteNetwork(load_metadata("EDDF"))
    t0 = time.perf_counter()
    for _ in range(20):
        rn.named("A16 N7 N 18")
    print(f"EDDF named route 'A16 N7 N 18': {(time.perf_counter() - t0) / 20 * 1e3:.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
