"""Copy a light snapshot of the pipeline's evidence into docs/evidence/ for the repository.

``results/`` is not versioned; this keeps the claims scorecard, every table and every figure
(PNG, two-thirds size, 256-colour palette) in the repository so that a reader sees the
evidence without running the pipeline. Run after ``snakemake --cores 2``:
``python tools/evidence_snapshot.py``.
"""

import shutil
from pathlib import Path

from PIL import Image

REPO = Path(__file__).resolve().parents[1]
RESULTS, OUT = REPO / "results", REPO / "docs" / "evidence"


def main():
    shutil.rmtree(OUT / "figures", ignore_errors=True)
    shutil.rmtree(OUT / "tables", ignore_errors=True)
    (OUT / "figures").mkdir(parents=True)
    (OUT / "tables").mkdir()
    for png in sorted((RESULTS / "figures").glob("*/fig_*.png")):  # one folder per figure family
        image = Image.open(png).convert("RGB")
        w, h = image.size
        image = image.resize((w * 2 // 3, h * 2 // 3), Image.LANCZOS).quantize(256, method=Image.Quantize.FASTOCTREE)
        image.save(OUT / "figures" / png.name, optimize=True)
    for table in sorted((RESULTS / "tables").glob("*")):
        shutil.copyfile(table, OUT / "tables" / table.name)
    shutil.copyfile(RESULTS / "report" / "claims.csv", OUT / "claims.csv")


if __name__ == "__main__":
    main()
