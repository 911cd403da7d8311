"""The contact a step or a forward dynamics acts with: :class:`Contact` (see
:meth:`graybox.robot.Robot.step`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from graybox.errors import GrayboxError
from graybox.symbolic.contact import DEFAULT_DAMPING, CompliantContact


@dataclass(frozen=True)
class Contact:
    """The contact of one mode; ``Contact()`` is free (plain ABA).

    Compliant *ground* contact, decided by geometry at every state, is not a mode's: it lives
    in ``Physics.ground`` (``graybox.symbolic.physics``).

    Attributes:
        frames: frames held in rigid point contact: the mode's contact-projected dynamics
            (the paper's); () is none.
        rows: the constrained linear rows (0=x, 1=y, 2=z) of each of those point contacts;
            None: all rows they can move along (``Robot.contact_rows(frames)``).
        damping: Tikhonov term added to the diagonal of the rigid contact solve's
            J_c A^-1 J_c^T, so that a rank-deficient mode (toe and heel of one foot) stays finite
            (``graybox.symbolic.contact``; not a Baumgarte velocity term).
        compliant: spring-damper surfaces acting throughout the mode (e.g. the cart's
            elastic wall), :class:`~graybox.symbolic.contact.CompliantContact` each.
    """

    frames: Sequence[str] = ()
    rows: Sequence[int] | None = None
    damping: float = DEFAULT_DAMPING
    compliant: Sequence[CompliantContact] = ()

    def __post_init__(self):
        for what in ("frames", "compliant"):
            if isinstance(getattr(self, what), str):
                raise GrayboxError(
                    f"Contact.{what} is a sequence, not a string: use ({getattr(self, what)!r},)"
                )
        object.__setattr__(self, "frames", tuple(self.frames))
        object.__setattr__(self, "compliant", tuple(self.compliant))
        if self.rows is not None:
            object.__setattr__(self, "rows", tuple(int(r) for r in self.rows))


def check_contact(contact: Contact | None) -> Contact:
    """Return ``contact`` (None: free), refusing anything but a Contact in one line."""
    if contact is None:
        return Contact()
    if not isinstance(contact, Contact):
        raise GrayboxError(
            f"contact must be a graybox.robot.Contact, got {contact!r}: pass "
            f"Contact(frames=...) (rigid frames), Contact(compliant=...) (surfaces)"
        )
    return contact
