"""Drawing a figure in a test: the figure of a family module, closed after the block (tests import this
module by name, like ``repository``)."""

from contextlib import contextmanager

import matplotlib.pyplot as plt


@contextmanager
def drawn(module, datasets, number):
    """Figure ``number`` of a family module, drawn from ``datasets`` and closed after the block."""
    fig = module.draw(datasets, number)
    try:
        yield fig
    finally:
        plt.close(fig)
