"""The paper's experiments as studies: the data-efficiency sweep, the gating studies, MBRL.

``sweep`` (one cell: fit the kinds on one training set) and ``gating`` are pure; ``results``
is the CSV store, ``ray_pool`` runs fits as Ray tasks, ``run`` and ``mbrl`` tie them to an
output folder, ``figures``, ``mbrl_figure`` and ``regenerate`` draw the paper's figures from
the CSVs alone, ``style`` names and colours them.
"""

from graybox.bench.results import COLUMNS, ResultsCorrupted, ResultsStore
from graybox.bench.summary import RunSummary
from graybox.bench.sweep import SIZES, TEST_SEED, TEST_SIZE, Cell, plan, run_cell

__all__ = [
    "COLUMNS",
    "SIZES",
    "TEST_SEED",
    "TEST_SIZE",
    "Cell",
    "ResultsCorrupted",
    "ResultsStore",
    "RunSummary",
    "plan",
    "run_cell",
]
