"""graybox: gray-box system identification of robots with Nested Mixtures of Experts."""

from graybox._version import __version__
from graybox.errors import GrayboxError

__all__ = ["__version__", "GrayboxError"]
