"""Every parameter of every public function, method and class is documented.

The idea of python-control's ``docstrings_test.py``: for each public module of the package
(``oscillation`` itself, the submodules it loads on first use, and every other module whose
name does not start with ``_``), each name in its ``__all__`` that is a function or a class
defined in the package, and each public method of such a class, must document every
parameter of its signature in the numpydoc ``Parameters`` (or ``Other Parameters``)
section. A class's constructor parameters go in the class docstring (or in ``__init__``'s).
"""

from __future__ import annotations

import enum
import importlib
import inspect
import pkgutil
import re
from collections.abc import Callable, Iterator

import pytest

import oscillation

SECTION = re.compile(r"^(?P<title>[A-Z][A-Za-z ]+)\n-{3,}[ \t]*$", flags=re.M)
PARAMETER_SECTIONS = {"Parameters", "Other Parameters"}


def documented_parameters(doc: str | None) -> set[str]:
    """The names a numpydoc docstring documents in its Parameters sections.

    An entry starts at the section's own indentation (``name : type``, ``name``, or a
    combined ``x0, v0 : float``); its description is indented below it. Stars are
    dropped, so ``**kwargs`` documents ``kwargs``.

    >>> doc = '''Summary.
    ...
    ...     Parameters
    ...     ----------
    ...     x0, v0 : float
    ...         The initial state.
    ...     t
    ...         Times: a list, e.g. ``t : float`` (not an entry).
    ...     **kwargs
    ...         Passed on.
    ...
    ...     Returns
    ...     -------
    ...     y : float
    ...     '''
    >>> sorted(documented_parameters(doc))
    ['kwargs', 't', 'v0', 'x0']
    """
    text = inspect.cleandoc(doc or "")
    headers = list(SECTION.finditer(text))
    names: set[str] = set()
    for header, following in zip(headers, [*headers[1:], None], strict=True):
        if header["title"].strip() not in PARAMETER_SECTIONS:
            continue
        body = text[header.end() : following.start() if following else len(text)]
        for line in body.splitlines():
            if not line.strip() or line[0].isspace():
                continue  # a blank line or a description
            for name in line.split(" : ")[0].split(","):
                names.add(name.strip().lstrip("*"))
    return names


def _module_names() -> list[str]:
    """``oscillation``, the lazily loaded submodules, and every module not named ``_...``."""
    found = {info.name for info in pkgutil.iter_modules(oscillation.__path__)}
    public = {name for name in found | set(oscillation._SUBMODULES) if not name.startswith("_")}
    return ["oscillation", *sorted(f"oscillation.{name}" for name in public)]


def _import(name: str):
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as error:
        if error.name == name:  # named in _SUBMODULES but not (yet) written
            pytest.skip(f"{name} does not exist")
        raise


def _ours(obj: object) -> bool:
    return getattr(obj, "__module__", "").split(".")[0] == "oscillation"


def _callables(module) -> Iterator[tuple[str, Callable, str | None]]:
    """(qualified name, callable whose signature counts, docstring that documents it)."""
    for name in getattr(module, "__all__", []):
        obj = getattr(module, name)
        if inspect.isfunction(obj) and _ours(obj):
            yield f"{obj.__module__}.{obj.__qualname__}", obj, obj.__doc__
        elif inspect.isclass(obj) and _ours(obj):
            yield from _class_callables(obj)


def _class_callables(cls: type) -> Iterator[tuple[str, Callable, str | None]]:
    qualified = f"{cls.__module__}.{cls.__qualname__}"
    if not issubclass(cls, enum.Enum):  # an Enum is not called with its members' fields
        init = cls.__dict__.get("__init__")
        doc = cls.__doc__ or ""
        if init is not None and init.__doc__:
            doc += "\n\n" + inspect.cleandoc(init.__doc__)
        yield qualified, cls, doc
    for base in cls.__mro__:
        if not _ours(base):
            continue
        for name, attr in vars(base).items():
            if name.startswith("_") and name != "__call__":
                continue
            if name in vars(cls) and base is not cls:
                continue  # overridden: checked where defined in cls
            if isinstance(attr, (staticmethod, classmethod)):
                attr = attr.__func__
            if inspect.isfunction(attr):
                yield f"{qualified}.{name}", attr, attr.__doc__


def _parameters(fn: Callable) -> list[str]:
    try:
        signature = inspect.signature(fn)
    except (TypeError, ValueError):  # pragma: no cover - a builtin without a signature
        return []
    names = list(signature.parameters)
    if inspect.isfunction(fn) and "." in fn.__qualname__ and names[:1] in (["self"], ["cls"]):
        names = names[1:]
    return names


def undocumented(module) -> list[str]:
    """``"qualified name: a, b"`` for every callable of ``module`` with undocumented parameters."""
    problems = []
    seen: set[int] = set()
    for qualified, fn, doc in _callables(module):
        if id(fn) in seen:
            continue
        seen.add(id(fn))
        missing = [p for p in _parameters(fn) if p not in documented_parameters(doc)]
        if missing:
            problems.append(f"{qualified}: {', '.join(missing)}")
    return problems


@pytest.mark.parametrize("name", _module_names())
def test_every_parameter_is_documented(name: str) -> None:
    problems = undocumented(_import(name))
    assert not problems, "parameters missing from the docstrings' Parameters sections:\n" + (
        "\n".join(problems)
    )


def test_the_check_sees_a_missing_parameter() -> None:
    """The check itself: an undocumented parameter and a combined entry."""

    def documented(x0: float, v0: float) -> None:
        """Summary.

        Parameters
        ----------
        x0, v0 : float
            The initial state.
        """

    def half(x0: float, v0: float) -> None:
        """Summary.

        Parameters
        ----------
        x0 : float
            The initial displacement.
        """

    assert _parameters(documented) == ["x0", "v0"]
    assert set(_parameters(documented)) <= documented_parameters(documented.__doc__)
    assert "v0" not in documented_parameters(half.__doc__)


def test_every_public_module_is_checked() -> None:
    names = _module_names()
    for module in ("oscillation.model", "oscillation.response", "oscillation.plots"):
        assert module in names
    assert not any(name.split(".")[-1].startswith("_") for name in names)
