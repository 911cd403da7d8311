"""The abstract expert around a mixture: a residual that reaches the physics through the
inner mixture's inputs (:mod:`graybox.nn.actuator`, :mod:`graybox.nn.force`)."""

from __future__ import annotations

from graybox.nn.expert import Expert


class InnerMixture(Expert):
    """Abstract: an expert that evaluates ``inner`` (a competitive mixture over the modes)
    with a residual of its own; it shows the inner mixture's top gate and mode experts, so
    warm starts and gate metrics reach them as they reach an MWB's.

    Args:
        inner: the mixture of the modes' white boxes.
    """

    def __init__(self, inner: Expert):
        super().__init__()
        self.nx, self.nu = inner.nx, inner.nu
        self.inner = inner

    @property
    def gate(self):
        """The inner mixture's top gate h (the warm start copies MWB's into it)."""
        return self.inner.gate

    @property
    def experts(self):
        """The inner mixture's mode experts (the gate metrics read them)."""
        return self.inner.experts
