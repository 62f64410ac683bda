"""etaxi-cosim: what on-board electric taxiing buys an airline or an airport.

Four layers joined by data contracts (see the README):

* ``traffic`` -- SUMO (libsumo) moves a day's schedule over a real airport network;
* ``profile`` -- the convex energetically-optimal path-following problem (thesis ch. 5);
* ``onboard`` -- dynamic simulation of the aircraft with ETS, APU and engines (ch. 3, 4, 6);
* ``fleet``   -- flight-phase penalty, economics and reports (ch. 7).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("etaxi-cosim")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+local"
