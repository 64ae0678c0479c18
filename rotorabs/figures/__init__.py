"""Thesis figures drawn from study datasets, one module per figure family (see docs/figures.md).

Each family module ``rotorabs.figures.<family>`` has ``FIGURES`` (figure number -> spec) and
``draw(datasets, number)``; shared code lives in :mod:`~rotorabs.figures.style` and the per-chapter
``s4_style``, ``s5_response_style``, ``se_style``. This package module imports nothing, so listing
the families does not import matplotlib.
"""
