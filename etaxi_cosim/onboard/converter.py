"""Power electronics and supply losses of the ETS (thesis section 4.6, eqs. 4.30, 4.31).

Each motor has its own AC/AC converter (section 4.8.2: one 100 kW converter per motor). The loss
model ``P_loss = P_loss,0 + gamma_1 P_e + gamma_2 P_e^2`` (4.30, Table 4.4) subsumes the
converter, cabling and APU-generator losses; the APU-generator must deliver
``P_ETS = P_e + P_loss`` (4.31). Applied per converter it reproduces the thesis' supply figure
of section 4.8.3: at ``P_e = 100 kW`` per converter ``1 - P_loss / P_e = 0.81``.

Regenerative braking (``P_e < 0``): there is no storage (section 4.1); the generated power is
burnt in a braking resistor, and the supply only feeds the constant control losses P_loss,0. So
for every sign of ``P_e``::

    P_supply = P_e + P_loss + P_dissipated,   P_loss = P_loss,0 + gamma_1 P_e+ + gamma_2 P_e+^2,
    P_dissipated = max(-P_e, 0),              P_e+ = max(P_e, 0)

which closes the energy balance of the issue (drawn = mechanical + copper + converter losses +
dissipated regeneration).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..params import load_section
from ._fleetdata import check_numbers
from ._jitcache import kernel

CV_P0_W = 0  #: constant losses P_loss,0 per converter [W] (Table 4.4)
CV_GAMMA1 = 1  #: linear loss coefficient gamma_1 [-]
CV_GAMMA2_PER_W = 2  #: quadratic loss coefficient gamma_2 [1/W]
CV_N = 3


@dataclass(frozen=True)
class ConverterSection:
    """``[converter]`` of ``fleets/ets/<VARIANT>.toml`` (Table 4.4), per motor converter.

    Attributes
    ----------
    loss_constant_w : float
        P_loss,0 [W].
    loss_linear : float
        gamma_1 [-].
    loss_quadratic_per_w : float
        gamma_2 [1/W].
    """

    loss_constant_w: float
    loss_linear: float
    loss_quadratic_per_w: float
    source: str = ""

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array indexed by ``CV_*``."""
        return np.array([self.loss_constant_w, self.loss_linear, self.loss_quadratic_per_w])


def load_converter(variant: str = "ETS-1.0") -> ConverterSection:
    """Load ``[converter]`` of an ETS variant."""
    c = load_section("ets", variant, "converter", ConverterSection)
    check_numbers(
        c,
        f"ets/{variant}.toml [converter]",
        nonnegative=("loss_constant_w", "loss_linear", "loss_quadratic_per_w"),
    )
    return c


@kernel
def converter_power(p_e_w: float, c: np.ndarray) -> tuple[float, float, float]:
    """Supply power of one motor converter (eqs. 4.30, 4.31, regeneration dissipated).

    Parameters
    ----------
    p_e_w : float
        Electrical power into the motor terminals [W] (eq. 4.4); negative when regenerating.
    c : ndarray
        Converter parameter array (``CV_*``).

    Returns
    -------
    p_supply_w, p_loss_w, p_dissipated_w : float
        Power drawn from the APU-generator [W] (>= P_loss,0), supply losses [W] (4.30), power
        burnt in the braking resistor [W]; ``p_supply = p_e + p_loss + p_dissipated``.

    Examples
    --------
    >>> c = np.array([50.0, 0.02, 1.7e-6])
    >>> round(1.0 - converter_power(100e3, c)[1] / 100e3, 2)  # section 4.8.3
    0.81
    """
    p_pos = max(p_e_w, 0.0)
    p_loss = c[CV_P0_W] + c[CV_GAMMA1] * p_pos + c[CV_GAMMA2_PER_W] * p_pos * p_pos
    p_diss = max(-p_e_w, 0.0)
    return p_pos + p_loss, p_loss, p_diss
