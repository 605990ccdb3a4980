"""solvo_analysis: read and analyse solvo runs (docs/analysis.md).

    import solvo_analysis as sa
    with sa.open_run("out/sphere_pour") as run:
        left = sa.remaining_solid(run)          # per solid: particles and fraction over time
        for step in run:
            fluid = step.select("fluid")        # by name, from the file's phase_values
        front = sa.surge_front(run)             # dam break: front position over time
        ratio = sa.excitation_ratio(run.step(-1))
        lee = sa.deposits_around(grains, boulder, channel)  # deposits per m^2 by region

Errors are SolvoError subclasses whose message names the file and what is missing.
"""
from .errors import LayoutError, NoSolidError, NotARunError, SolvoError, UnknownPhaseError
from .measures import RemainingSolid, SurgeFront, excitation_ratio, remaining_solid, surge_front, toe
from .deposits import DepositRegions, deposits_around, footprint, strata_by_e0
from .log import read_dissolution_log
from .run import Run, Step, open_run, parse_phase_values, solid_names_from_scene

__version__ = "0.1.0"
__all__ = [
    "Run", "Step", "open_run", "parse_phase_values", "solid_names_from_scene",
    "RemainingSolid", "SurgeFront", "remaining_solid", "surge_front", "excitation_ratio", "toe",
    "read_dissolution_log", "DepositRegions", "deposits_around", "footprint", "strata_by_e0",
    "SolvoError", "NotARunError", "LayoutError", "NoSolidError", "UnknownPhaseError",
]
