# SPDX-License-Identifier: MIT
# The cspace Python package: re-exports the C++ extension cspace._cspace.
"""cspace: exact 2-D collision geometry, configuration spaces and path planning.

Bindings of the C++ library cspace. Coordinates are exact decimals: pass a str ('0.1') for an
exact value, a float for its binary value, an int for itself. Paths and point sets are NumPy
float64 arrays of shape (N, 2), SE(2) poses (N, 3) as (x, y, yaw) with yaw in radians. Bad input
raises cspace.Error (cspace.ParseError with path, line and column for files,
cspace.InvalidArgument for arguments); expected outcomes of queries are statuses.
"""

try:
    import numpy  # noqa: F401  (the extension needs it: paths and point sets are NumPy arrays)
except ImportError as error:  # pragma: no cover - a machine without NumPy
    raise ImportError("cspace needs NumPy: on Debian, apt-get install python3-numpy and use /usr/bin/python3") from error

from . import _cspace
from ._cspace import *  # noqa: F401,F403

__version__: str = _cspace.__version__
# Everything public, except the names that would shadow builtins on a star import (format,
# reversed); those stay reachable as cspace.format and cspace.reversed.
__all__ = [name for name in dir(_cspace) if not name.startswith("_") and name not in ("format", "reversed")]
