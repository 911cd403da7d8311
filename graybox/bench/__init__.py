"""The paper's supervised experiments: the data-efficiency sweep and the gating studies.

``sweep`` (one cell: fit the kinds on one training set) and ``gating`` are pure;
``results`` is the CSV store, ``ray_pool`` runs fits as Ray tasks, ``run`` ties them to an
output folder, ``figures`` draws the paper's figures from the CSVs alone.
"""

from graybox.bench.results import COLUMNS, ResultsCorrupted, ResultsStore
from graybox.bench.sweep import SIZES, SYSTEMS, TEST_SEED, TEST_SIZE, Cell, plan, run_cell

__all__ = ["COLUMNS", "SIZES", "SYSTEMS", "TEST_SEED", "TEST_SIZE", "Cell", "ResultsCorrupted",
           "ResultsStore", "plan", "run_cell"]
