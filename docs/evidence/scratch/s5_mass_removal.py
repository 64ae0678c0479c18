"""Scratch study (not a pipeline job): how the S5 response claims depend on where the blade mass that
compensates the absorber is taken from. The thesis says only that "the mass of the rotor blade with the
absorber is adjusted such that both systems have the same total mass" (Section 5.8.1).

Three conventions, each on the BO-105-type 27-case sweep at the stated run's baseline trim, 12 equal
elements with the nodes nearest to a - R/12, a and a + R/12 moved onto them:

* ``uniform``: the package's convention, the blade's mass per length scaled by 1 - alpha_m;
* ``local``: the absorber's mass taken from the span of R/6 centred on the absorber (the mass per length
  there lowered by m_a / (R/6); the edges are nodes, so the element integrals stay exact);
* ``added``: nothing taken (the absorber's mass added to the blade), which the thesis' statement excludes;
  shown as the other bound.

Run from the repository root after the pipeline (it reads results/s5/s5_bo105_trim.nc):
``python docs/evidence/scratch/s5_mass_removal.py > docs/evidence/scratch/s5_mass_removal.txt``.
"""

import numpy as np

from rotorabs.datasets import open_dataset
from rotorabs.models.blade import absorber, beam
from rotorabs.models.blade import trim as trim_model
from rotorabs.studies import s5_response as s5

HOLE = 1.0 / 6.0
"""Span (r/R) the ``local`` convention takes the absorber's mass from."""


def holed_section(section, station, removed_per_length):
    """``section`` with its mass per length lowered by ``removed_per_length`` on ``station -+ HOLE / 2``."""
    lo, hi = station - HOLE / 2, station + HOLE / 2
    x = np.concatenate([section.x[section.x < lo], [lo, lo, hi, hi], section.x[section.x > hi]])
    mass = np.interp(x, section.x, section.mass)
    mass[np.searchsorted(x, lo) + 1:np.searchsorted(x, hi) + 1] -= removed_per_length
    return beam.Section(x, mass, *(np.interp(x, section.x, p) for p in (section.ei_flap, section.ei_lag,
                                                                        section.twist)))


class Setup(s5.RotorSetup):
    """The S5 rotor set-up with the absorber's mass compensated by ``convention``."""

    convention = "uniform"

    def system(self, alpha_m, a=0.5, zeta_a=0.3):
        d = self.data
        section = d.section
        self.section_in_use = section
        if not alpha_m:
            return super().system(alpha_m, a, zeta_a)
        blade_mass = section.mass_moment(0)
        ab = absorber.tuned(a, alpha_m * blade_mass, zeta_a, 1.0, self.nu_lag, s5.STATIC_OFFSET)
        scale = 1.0 - alpha_m if self.convention == "uniform" else 1.0
        if self.convention == "local":
            section = holed_section(section, a, alpha_m * blade_mass / HOLE)
        self.section_in_use = section
        nodes = beam.mesh(self.n_elements, root=d.section.x[0], stations=[a - HOLE / 2, a, a + HOLE / 2])
        blade = beam.assemble(section, nodes, collective=d.collective, precone=d.precone, mass_scale=scale,
                              point_forces=[ab.tension_share()])
        return absorber.attach(blade, ab, d.precone)

    def build(self, system, alpha_m):
        n = min(self.n_modes + (1 if alpha_m else 0), system.M.shape[-1])
        return trim_model.Rotor.build(system, self.params, self.section_in_use, n_modes=n,
                                      static_offset=s5.STATIC_OFFSET if alpha_m else 0.0)


def main():
    trim = open_dataset("results/s5/s5_bo105_trim.nc")
    rows = {}
    for convention in ("uniform", "local", "added"):
        Setup.convention = convention
        sweep = s5._sweep(Setup("bo105", 12, 8), trim, (0.3, 0.5, 0.7), (0.3, 0.5, 0.7), (0.01, 0.03, 0.05), 5, 72,
                          11, f"S5 sweep, blade mass compensation {convention}")
        rows[convention] = {q["claim"]: (q["thesis"], q["computed"]) for q in s5.thesis_percentages(sweep)
                            if q["claim"] and not q["claim"].startswith("S5.stiffness_ratio")}
    print("| claim | thesis | " + " | ".join(rows) + " |")
    print("|---|---|" + "---|" * len(rows))
    for claim, (thesis, _) in rows["uniform"].items():
        print(f"| {claim} | {thesis:g} | " + " | ".join(f"{rows[c][claim][1]:.2f}" for c in rows) + " |")


if __name__ == "__main__":
    main()
