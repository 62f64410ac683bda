"""APU-generator: fuel flow over delivered power and emissions (thesis section 4.7, Table 4.5).

The APU runs at constant speed and its fuel flow is a parabola of the total power it delivers,
in kW (Figure 4.5, Table 4.5)::

    W_f = (75 + 0.2675 P - 3.5e-4 P^2) / 3600   [kg/s],  P in kW

(the printed "3.5 10^4" can only be 3.5e-4: with it the curve gives the 78 / 95 / 130 kg/h of
section 2.3.2 at idle / full generator / full load; with 3.5e4 it would be negative). The
total power is the ETS demand (4.31) plus a constant 25 kW for the aircraft systems and 105 kW
of bleed air for 30 s at each main engine start. Emissions are fuel times the average
small-jet APU indices of Table 4.5; CO2 is 3.16 kg per kg of fuel.

Above the vertex of the parabola (about 382 kW, more than the APU delivers) the fuel flow is
held at its maximum instead of decreasing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..params import load_section
from ._fleetdata import check_numbers
from ._jitcache import kernel

AP_C0_KGPH = 0  #: constant term [kg/h]
AP_C1_KGPH_PER_KW = 1  #: linear term [kg/h per kW]
AP_C2_KGPH_PER_KW2 = 2  #: quadratic term [kg/h per kW^2] (negative)
AP_SYSTEMS_W = 3  #: aircraft systems load [W]
AP_START_W = 4  #: bleed load during one engine start [W]
AP_START_S = 5  #: duration of the bleed load per engine start [s]
AP_EI_CO2 = 6  #: CO2 index [kg/kg]
AP_EI_CO = 7  #: CO index [kg/kg] (Table 4.5 gives g/kg)
AP_EI_HC = 8  #: HC index [kg/kg]
AP_EI_NOX = 9  #: NOx index [kg/kg]
AP_N = 10


@dataclass(frozen=True)
class ApuFuelSection:
    """``[fuel]`` of ``fleets/apu/<NAME>.toml`` (Table 4.5, section 4.7)."""

    fuel_flow_c0_kgph: float
    fuel_flow_c1_kgph_per_kw: float
    fuel_flow_c2_kgph_per_kw2: float
    systems_load_w: float
    engine_start_load_w: float
    engine_start_duration_s: float
    source: str = ""


@dataclass(frozen=True)
class ApuEmissionsSection:
    """``[emissions]`` of ``fleets/apu/<NAME>.toml``: indices in g/kg, CO2 in kg/kg."""

    ei_co_gpkg: float
    ei_hc_gpkg: float
    ei_nox_gpkg: float
    ei_co2_kgpkg: float
    source: str = ""


@dataclass(frozen=True)
class Apu:
    """APU-generator parameters (``[fuel]`` and ``[emissions]``)."""

    fuel: ApuFuelSection
    emissions: ApuEmissionsSection

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array indexed by ``AP_*`` (indices converted to kg/kg)."""
        f, e = self.fuel, self.emissions
        a = np.zeros(AP_N)
        a[AP_C0_KGPH] = f.fuel_flow_c0_kgph
        a[AP_C1_KGPH_PER_KW] = f.fuel_flow_c1_kgph_per_kw
        a[AP_C2_KGPH_PER_KW2] = f.fuel_flow_c2_kgph_per_kw2
        a[AP_SYSTEMS_W] = f.systems_load_w
        a[AP_START_W] = f.engine_start_load_w
        a[AP_START_S] = f.engine_start_duration_s
        a[AP_EI_CO2] = e.ei_co2_kgpkg
        a[AP_EI_CO] = e.ei_co_gpkg * 1e-3
        a[AP_EI_HC] = e.ei_hc_gpkg * 1e-3
        a[AP_EI_NOX] = e.ei_nox_gpkg * 1e-3
        return a


def load_apu(name: str = "APU-131-9A") -> Apu:
    """Load ``fleets/apu/<name>.toml``."""
    fuel = load_section("apu", name, "fuel", ApuFuelSection)
    emissions = load_section("apu", name, "emissions", ApuEmissionsSection)
    check_numbers(
        fuel,
        f"apu/{name}.toml [fuel]",
        positive=("fuel_flow_c0_kgph",),
        nonnegative=("systems_load_w", "engine_start_load_w", "engine_start_duration_s"),
    )
    check_numbers(
        emissions,
        f"apu/{name}.toml [emissions]",
        nonnegative=("ei_co_gpkg", "ei_hc_gpkg", "ei_nox_gpkg", "ei_co2_kgpkg"),
    )
    return Apu(fuel=fuel, emissions=emissions)


@kernel
def apu_power_w(p_ets_w: float, engine_starts_active: float, a: np.ndarray) -> float:
    """Total power requested from the APU [W] (section 4.7).

    Parameters
    ----------
    p_ets_w : float
        ETS supply demand (sum of eq. 4.31 over the converters) [W]; 0 without ETS.
    engine_starts_active : float
        Number of main engines currently in the bleed phase of their start (0, 1, ...).
    a : ndarray
        APU parameter array (``AP_*``).

    Returns
    -------
    float
        ``P_ETS + P_systems + n_start * P_bleed`` [W].
    """
    return p_ets_w + a[AP_SYSTEMS_W] + engine_starts_active * a[AP_START_W]


@kernel
def fuel_flow_kgps(p_apu_w: float, a: np.ndarray) -> float:
    """APU fuel flow at total delivered power ``p_apu_w`` [kg/s] (Table 4.5).

    The power is converted to kW for the parabola and limited to ``[0, P_vertex]``.

    Examples
    --------
    >>> a = np.array([75.0, 0.2675, -3.5e-4, 25e3, 105e3, 30.0, 3.16, 8.67e-3, 0.71e-3, 6.8e-3])
    >>> round(fuel_flow_kgps(85e3, a) * 3600.0, 1)  # full generator power, section 2.3.2
    95.2
    """
    p_kw = max(p_apu_w, 0.0) * 1e-3
    c1 = a[AP_C1_KGPH_PER_KW]
    c2 = a[AP_C2_KGPH_PER_KW2]
    if c2 < 0.0:
        p_kw = min(p_kw, -c1 / (2.0 * c2))
    return (a[AP_C0_KGPH] + c1 * p_kw + c2 * p_kw * p_kw) / 3600.0


@kernel
def emission_rates_kgps(fuel_flow: float, a: np.ndarray) -> tuple[float, float, float, float]:
    """Emission mass flows ``(co2, co, hc, nox)`` [kg/s] for an APU fuel flow [kg/s]."""
    return (
        fuel_flow * a[AP_EI_CO2],
        fuel_flow * a[AP_EI_CO],
        fuel_flow * a[AP_EI_HC],
        fuel_flow * a[AP_EI_NOX],
    )
