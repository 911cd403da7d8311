"""Contact modes: tuples of distinct, existing frames."""

from __future__ import annotations

import pytest

from graybox.errors import GrayboxError
from graybox.symbolic.modes import check_mode


def test_a_string_mode_is_refused_with_advice():
    """check_mode('toe') says to pass a tuple instead of reading the frame 't'."""
    with pytest.raises(GrayboxError, match=r"\('toe',\)"):
        check_mode("toe", ["toe", "heel"])
