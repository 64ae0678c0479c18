"""Compare the datasets of two results/ trees: what a change to the code did to the numbers.

``python tools/compare_results.py OLD/results NEW/results [--rtol 1e-8]`` prints, per dataset, the
variables and coordinates that are new, gone, or differ by more than ``rtol`` (relative to the
larger magnitude of the two, NaN equal to NaN), with the largest relative difference, and exits
non-zero if any shared variable differs. Global attributes (commit, hashes) are not compared.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

from rotorabs.datasets import open_dataset


def relative_difference(a, b):
    """Largest ``|a - b| / max(|a|, |b|)`` over the entries (0 where both are 0 or both NaN)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    both_nan = np.isnan(a) & np.isnan(b)
    scale = np.maximum(np.abs(a), np.abs(b))
    diff = np.where(both_nan | (scale == 0), 0.0, np.abs(a - b) / np.where(scale == 0, 1.0, scale))
    return float(np.nanmax(np.where(np.isnan(a) ^ np.isnan(b), np.inf, diff))) if diff.size else 0.0


def compare(old, new, rtol):
    """Lines describing the differences between datasets ``old`` and ``new``; (lines, n_differing)."""
    lines, differing = [], 0
    names_old, names_new = set(old.variables), set(new.variables)
    for name in sorted(names_new - names_old):
        lines.append(f"  new      {name} {dict(new[name].sizes)}")
    for name in sorted(names_old - names_new):
        lines.append(f"  gone     {name}")
    for name in sorted(names_old & names_new):
        a, b = old[name], new[name]
        if a.dims != b.dims or a.shape != b.shape:
            lines.append(f"  reshaped {name}: {dict(a.sizes)} -> {dict(b.sizes)}")
            differing += 1
        elif a.dtype.kind in "fiucb" and b.dtype.kind in "fiucb":
            rel = relative_difference(a.values, b.values)
            if rel > rtol:
                absolute = float(np.nanmax(np.abs(a.values.astype(float) - b.values.astype(float))))
                count = int(np.sum(~np.isclose(a.values, b.values, rtol=rtol, atol=0.0, equal_nan=True)))
                lines.append(f"  differs  {name}: largest relative difference {rel:.3g}, largest absolute "
                             f"{absolute:.3g}, {count} of {a.size} entries")
                differing += 1
        elif not np.array_equal(a.values, b.values):
            lines.append(f"  differs  {name} (non-numeric values)")
            differing += 1
    return lines, differing


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--rtol", type=float, default=1e-8)
    args = parser.parse_args()
    old_files = {p.relative_to(args.old) for p in args.old.rglob("*.nc")}  # every scenario's and the bundle's
    new_files = {p.relative_to(args.new) for p in args.new.rglob("*.nc")}
    total = 0
    for rel in sorted(old_files | new_files):
        if rel not in new_files:
            print(f"{rel}: only in {args.old}")
            continue
        if rel not in old_files:
            print(f"{rel}: only in {args.new}")
            continue
        lines, differing = compare(open_dataset(args.old / rel), open_dataset(args.new / rel), args.rtol)
        total += differing
        print(f"{rel}:" + ("" if lines else f" equal within rtol {args.rtol:g}"))
        for line in lines:
            print(line)
    print(f"\n{len(old_files & new_files)} datasets compared; {total} shared variables differ beyond {args.rtol:g}")
    sys.exit(1 if total else 0)


if __name__ == "__main__":
    main()
