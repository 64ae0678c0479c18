"""What the two Appendix E figure families share: the azimuth axis, the finish, the title line.

Units as the thesis plots them: deflections in cm (HART I) or in (Fig E-3), loads nondimensional
(forces by ``m0 Omega^2 R^2``, moments by ``m0 Omega^2 R^3``), in the thesis' sign (the load the
inboard part or the hub applies to the blade outboard, so the centrifugal axial force is negative).
"""

from __future__ import annotations

import numpy as np

from rotorabs.figures import style


def azimuth_axis(ax):
    """Blade azimuth 0-360 deg x axis, ticks every 45 deg."""
    ax.set_xlim(0.0, 360.0)
    ax.set_xticks(np.arange(0, 361, 45))
    ax.set_xlabel("Blade azimuth, psi (deg)")


def finish(fig, ax, title, legend=True):
    """:func:`rotorabs.figures.style.finish` with the Appendix-E figures' smaller title line."""
    return style.finish(fig, ax, title, title_size=8, legend=legend)


def title(number: str, spec: dict) -> str:
    """``Fig <number>: <spec title>``, the title line of an Appendix E figure."""
    return f"Fig {number}: {spec['title']}"
