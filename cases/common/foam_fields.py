"""The internalField reader of OpenFOAM fields: rfbcoating.openfoam.read_field (kept under this
name for the scripts that import it)."""
from rfbcoating.openfoam import read_field  # noqa: F401
