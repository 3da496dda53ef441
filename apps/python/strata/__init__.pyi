# SPDX-License-Identifier: MIT
# Types of the strata package (strata/__init__.py); strata.qmc has its own stub.
from . import dask as dask
from . import qmc as qmc
from ._strata import Film as Film
from ._strata import isas as isas
from ._strata import points as points
from ._strata import randomize_modes as randomize_modes
from ._strata import samplers as samplers
from ._strata import sequences as sequences
from ._strata import version as version

__version__: str
__all__: list[str]
