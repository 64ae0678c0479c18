"""Scratch study (not a pipeline job): the absorber's compensating blade mass taken from a window of width
``w`` (r/R) centred on the absorber, ``w`` scanned, on the BO-105-type 27-case sweep at the stated run's
baseline trim (12 equal elements, nodes moved onto the window's edges and the absorber, so the element
integrals stay exact). The window is clipped to the blade; the mass per length in it is lowered by
``m_a / (clipped width)``, so the total mass always equals the blade's without the absorber. ``w = 1/6``
is the ``local`` convention of ``s5_mass_removal.py``. Widths below about 0.1 make the mass per length
negative at ``alpha_m = 0.05`` and are not physical.

Question: can one width, fitted on ``S5.flap_p2p.max_increase`` (0.7 %), reproduce
``S5.hub_4p.outboard_decrease`` (10 %)?

Run from the repository root after the pipeline (it reads results/s5/s5_bo105_trim.nc):
``python docs/evidence/scratch/s5_mass_removal_width.py > docs/evidence/scratch/s5_mass_removal_width.txt``.
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import s5_mass_removal as conventions  # noqa: E402  (the scratch study beside this one)

from rotorabs.datasets import open_dataset  # noqa: E402
from rotorabs.models.blade import absorber, beam  # noqa: E402
from rotorabs.studies import s5_response as s5  # noqa: E402

WIDTHS = (0.1, 1 / 6, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
CLAIMS = ("S5.flap_p2p.max_increase", "S5.hub_4p.outboard_decrease",
          "S5.root_drag_shear.increase.a=0.7.zeta_a=0.3.alpha_m=0.05", "S5.absorber_amp.max",
          "S5.root_vertical_shear.max_change", "S5.root_radial_shear.max_change")


class WindowSetup(conventions.Setup):
    """The S5 rotor set-up with the absorber's mass taken from the window ``a -+ width / 2``."""

    width = 1 / 6

    def system(self, alpha_m, a=0.5, zeta_a=0.3):
        d = self.data
        self.section_in_use = d.section
        if not alpha_m:
            return s5.RotorSetup.system(self, alpha_m, a, zeta_a)
        section = d.section
        blade_mass = section.mass_moment(0)
        ab = absorber.tuned(a, alpha_m * blade_mass, zeta_a, 1.0, self.nu_lag, s5.STATIC_OFFSET)
        root = section.x[0]
        lo, hi = max(a - self.width / 2, root), min(a + self.width / 2, 1.0)
        x = np.concatenate([section.x[section.x < lo], [lo, lo, hi, hi], section.x[section.x > hi]])
        mass = np.interp(x, section.x, section.mass)
        mass[np.searchsorted(x, lo) + 1:np.searchsorted(x, hi) + 1] -= alpha_m * blade_mass / (hi - lo)
        section = beam.Section(x, mass, *(np.interp(x, d.section.x, p)
                                          for p in (d.section.ei_flap, d.section.ei_lag, d.section.twist)))
        self.section_in_use = section
        nodes = beam.mesh(self.n_elements, root=root, stations=[s for s in (lo, a, hi) if root < s < 1.0])
        blade = beam.assemble(section, nodes, collective=d.collective, precone=d.precone, mass_scale=1.0,
                              point_forces=[ab.tension_share()])
        return absorber.attach(blade, ab, d.precone)


def main():
    trim = open_dataset("results/s5/s5_bo105_trim.nc")
    print("| window w (r/R) | " + " | ".join(CLAIMS) + " |")
    print("|---|" + "---|" * len(CLAIMS))
    thesis = {}
    for width in WIDTHS:
        WindowSetup.width = width
        sweep = s5._sweep(WindowSetup("bo105", 12, 8), trim, (0.3, 0.5, 0.7), (0.3, 0.5, 0.7), (0.01, 0.03, 0.05),
                          5, 72, 11, f"S5 sweep, blade mass from a window of {width:.3f} R")
        rows = {q["claim"]: q for q in s5.thesis_percentages(sweep) if q["claim"]}
        thesis = {c: rows[c]["thesis"] for c in CLAIMS}
        print(f"| {width:.3f} | " + " | ".join(f"{rows[c]['computed']:.2f}" for c in CLAIMS) + " |")
    print("| thesis | " + " | ".join(f"{thesis[c]:g}" for c in CLAIMS) + " |")


if __name__ == "__main__":
    main()
