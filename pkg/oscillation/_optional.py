"""Importing a dependency on first use, with a message that says how to install it.

The heavy packages are imported inside the functions that need them (so that
``import oscillation`` loads numpy only); when one is missing, :func:`require` raises
an ``ImportError`` that names the package and the ``pip install`` line, instead of a
bare ``ModuleNotFoundError`` from deep inside a plotting call.

Examples
--------
>>> require("math").sqrt(4.0)
2.0
"""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = ["require"]

#: The pip name of each module imported on use, where it differs from the module's.
PACKAGES = {"PIL": "pillow", "imageio_ffmpeg": "imageio-ffmpeg", "control": "control"}


def require(module: str, *, extra: str | None = None, purpose: str | None = None) -> ModuleType:
    """Import ``module``; when its package is missing, an ImportError naming the install.

    Parameters
    ----------
    module : str
        The module to import, e.g. ``"control"`` or ``"matplotlib.pyplot"``.
    extra : str, optional
        The extra of ``oscillation`` that installs it (``"notebook"``, ``"test"``).
    purpose : str, optional
        What needs it, for the message (default: ``"oscillation"``).

    Returns
    -------
    module
        The imported module.

    Raises
    ------
    ImportError
        When the package is not installed: the message names it and the ``pip install``
        line (a missing dependency *of* that package is not hidden: its own error stays).

    Examples
    --------
    >>> require("nosuch", purpose="the example")
    Traceback (most recent call last):
    ...
    ImportError: the example needs the package 'nosuch', which is not installed: pip install nosuch
    """
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        top = module.partition(".")[0]
        if exc.name is not None and exc.name.partition(".")[0] != top:
            raise  # something the package itself needs: its own message is the clearer one
        package = PACKAGES.get(top, top)
        how = f"pip install {package}"
        if extra is not None:
            how += f" (or pip install 'oscillation[{extra}]')"
        raise ImportError(
            f"{purpose or 'oscillation'} needs the package {package!r}, which is not "
            f"installed: {how}",
            name=top,
        ) from exc
