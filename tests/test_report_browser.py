"""The HTML report opens in a real headless Chromium without console errors, all figures drawn.

Chromium comes from Debian's ``chromium`` package (``make browser`` installs it; ``make test``
runs that first when run as root). It is driven through the Chrome DevTools protocol over a
local WebSocket (``websocket-client``). The network stays closed: the page must need nothing
from outside, and Chromium is started with its background networking disabled.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from etaxi_cosim.fleet import economics as ec
from etaxi_cosim.fleet import flight_penalty as fp
from etaxi_cosim.fleet import inventory as inv
from etaxi_cosim.fleet import report as rp

CHROMIUM = Path("/usr/bin/chromium")


def _require_chromium() -> str:
    exe = str(CHROMIUM) if CHROMIUM.exists() else shutil.which("chromium")
    if not exe:
        msg = "chromium not installed (run 'make browser': apt-get install -y chromium)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)
    return exe


class Browser:
    """A headless Chromium with one page, spoken to over the DevTools protocol."""

    def __init__(self, exe: str) -> None:
        import websocket

        self.profile = tempfile.mkdtemp(prefix="etaxi-chromium-")
        self.proc = subprocess.Popen(
            [
                exe,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-dev-shm-usage",
                f"--user-data-dir={self.profile}",
                "--remote-debugging-port=0",
                "--remote-debugging-address=127.0.0.1",
                "about:blank",
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        port_file = Path(self.profile) / "DevToolsActivePort"
        deadline = time.monotonic() + 30
        while not (port_file.exists() and port_file.read_text().strip()):
            if time.monotonic() > deadline or self.proc.poll() is not None:
                self.close()
                raise RuntimeError("chromium did not start its DevTools endpoint")
            time.sleep(0.1)
        port = int(port_file.read_text().split()[0])
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
            pages = [t for t in json.load(r) if t.get("type") == "page"]
        self.ws = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=30)
        self._id = 0
        self.events: list[dict] = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable")

    def call(self, method: str, **params) -> dict:
        self._id += 1
        self.ws.send(json.dumps({"id": self._id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self._id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            self.events.append(msg)

    def open(self, url: str, timeout_s: float = 30.0) -> None:
        self.events.clear()
        self.call("Page.navigate", url=url)
        deadline = time.monotonic() + timeout_s
        while not any(e.get("method") == "Page.loadEventFired" for e in self.events):
            if time.monotonic() > deadline:
                raise TimeoutError(f"{url} did not finish loading")
            self.events.append(json.loads(self.ws.recv()))

    def evaluate(self, expr: str):
        res = self.call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        return res["result"].get("value")

    def errors(self) -> list[str]:
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append(p["exceptionDetails"].get("text", "exception"))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append(" ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append(p["entry"].get("text", "log error"))
        return out

    def close(self) -> None:
        try:
            self.ws.close()
        except Exception:  # noqa: BLE001 - best-effort shutdown
            pass
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


FIGURE_CHECK = """
(async () => {
  const imgs = Array.from(document.images);
  await Promise.all(imgs.map(i => i.decode().catch(() => null)));
  const svgs = Array.from(document.querySelectorAll('svg'));
  return {
    images: imgs.length,
    broken: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.id || i.alt),
    svgs: svgs.length,
    empty_svgs: svgs.filter(s => s.getBBox().width <= 0).length,
    external: Array.from(document.querySelectorAll('[src],[href]'))
      .map(e => e.getAttribute('src') || e.getAttribute('href'))
      .filter(u => /^(https?:)?\\/\\//.test(u)),
    title: document.title,
  };
})()
"""


@pytest.fixture(scope="module")
def browser():
    b = Browser(_require_chromium())
    yield b
    b.close()


def _synthetic_report(out_dir: Path) -> Path:
    from test_inventory import synthetic_day

    day = synthetic_day(18)
    df = inv.to_frame(day)
    fit = fp.load_fit("A320")
    prices = ec.load_prices()
    bmap, be = rp.thesis_style_inputs(df, fit=fit, prices=prices)
    t = np.linspace(0, 900, 200)
    temps = [rp.Trace(f"XX{i}", t, 50 + (90 + 10 * i) * (1 - np.exp(-t / 400))) for i in range(3)]
    speeds = [
        rp.Trace("XX101", t, 8 * np.sin(t / 290) ** 2, x_ref=t, y_ref=8.5 * np.sin(t / 280) ** 2)
    ]
    amap = rp.AirportMap(
        lines_xy_m=[np.array([[0, 0], [1000, 0], [1000, 800]]), np.array([[0, 0], [0, 600]])],
        hold_x_m=np.array([1000.0, 0.0]),
        hold_y_m=np.array([800.0, 600.0]),
        hold_delay_s=np.array([95.0, 20.0]),
        hold_names=["18-N", "25C"],
    )
    inputs = rp.ReportInputs(
        movements=df,
        title="Synthetic day",
        basis="synthetic test day of 18 movements",
        balance_maps=[bmap],
        break_even=be,
        temperature_traces=temps,
        speed_profiles=speeds,
        airport_map=amap,
        run_facts={"feedback rounds": 3, "feedback residual [s]": 1.2},
    )
    return rp.write_report(inputs, out_dir)


def test_report_renders_in_chromium(browser, tmp_path):
    path = _synthetic_report(tmp_path / "report")
    text = path.read_text()
    assert "http://" not in text and "https://" not in text  # offline: nothing to fetch
    browser.open(path.resolve().as_uri())
    res = browser.evaluate(FIGURE_CHECK)
    assert browser.errors() == []
    assert res["title"] == "Synthetic day"
    # day totals, costs, balance map, break-even, temperatures, speeds, airport map
    assert res["images"] == 7
    assert res["broken"] == []
    assert res["empty_svgs"] == 0 and res["external"] == []


def test_checker_sees_broken_figures_and_errors(browser, tmp_path):
    # the same checks on a page that is broken on purpose: they must report it
    bad = tmp_path / "bad.html"
    bad.write_text(
        "<!DOCTYPE html><html><head><title>bad</title></head><body>"
        '<img id="x" src="data:image/png;base64,AAAA">'
        "<script>console.error('deliberate');</script></body></html>"
    )
    browser.open(bad.resolve().as_uri())
    res = browser.evaluate(FIGURE_CHECK)
    assert res["broken"] == ["x"]
    assert any("deliberate" in e for e in browser.errors())


def test_report_command_rebuilds_from_inventory(tmp_path):
    import argparse
    import re

    from test_inventory import synthetic_day

    paths = inv.write_inventory(synthetic_day(12), tmp_path / "day")
    parser = argparse.ArgumentParser()
    rp.configure(parser)
    args = parser.parse_args([str(paths["movements_parquet"]), "--out", str(tmp_path / "day")])
    assert rp.run(args) == 0
    text = (tmp_path / "day" / "index.html").read_text()
    srcs = re.findall(r'<img [^>]*src="([^"]+)"', text)
    assert len(srcs) == 4  # day totals, costs, balance map, break-even
    assert all(s.startswith("data:image/png;base64,") for s in srcs)
    assert "No temperature traces." in text  # absent inputs are said, not silently dropped
