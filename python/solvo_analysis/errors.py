"""The exceptions of solvo_analysis. Each message names the file and what is missing."""


class SolvoError(Exception):
    """Base of every error this package raises about a run's files."""


class NotARunError(SolvoError, FileNotFoundError):
    """The folder holds no solvo output (no particles.h5 of the hdf5 writer)."""


class LayoutError(SolvoError):
    """A file lacks what solvo's current layout has (an older layout, or a column left out
    with the writer's `fields`)."""


class NoSolidError(SolvoError):
    """A solid measure was asked of a run without solid particles."""


class UnknownPhaseError(SolvoError, ValueError):
    """A phase name that the run's `phase_values` (or the derived selections) do not list."""
