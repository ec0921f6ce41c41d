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
    ends = [following.start() for following in headers[1:]] + [len(text)] * bool(headers)
    for header, end in zip(headers, ends, strict=True):
        if header["title"].strip() not in PARAMETER_SECTIONS:
            continue
        body = text[header.end() : end]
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


def _modules() -> Iterator[object]:
    for name in _module_names():
        try:
            yield importlib.import_module(name)
        except ModuleNotFoundError as error:
            if error.name != name:  # a module that exists but fails to import
                raise  # (one named in _SUBMODULES but not written yet is left out)


def _ours(obj: object) -> bool:
    return (getattr(obj, "__module__", None) or "").split(".")[0] == "oscillation"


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
    # The constructor is documented by the class of the package that defines __init__ (a
    # subclass that inherits it need not repeat it); one inherited from outside the
    # package (matplotlib's Figure, Enum) is documented there.
    owner = next((c for c in cls.__mro__ if "__init__" in vars(c)), object)
    if (owner is cls or owner is object) and not issubclass(cls, enum.Enum):
        init = vars(cls).get("__init__")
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
                continue  # overridden in cls
            if isinstance(attr, (staticmethod, classmethod)):
                attr = attr.__func__
            if inspect.isfunction(attr) and _ours(attr):  # (not matplotlib's generated set)
                yield f"{base.__module__}.{base.__qualname__}.{name}", attr, attr.__doc__


def _parameters(fn: Callable) -> list[str]:
    names = list(inspect.signature(fn).parameters)
    if inspect.isfunction(fn) and "." in fn.__qualname__ and names[:1] in (["self"], ["cls"]):
        names = names[1:]
    return names


def public_callables() -> dict[str, tuple[Callable, str | None]]:
    """Every public callable of the package once, by its qualified name."""
    found: dict[str, tuple[Callable, str | None]] = {}
    for module in _modules():
        for qualified, fn, doc in _callables(module):
            found.setdefault(qualified, (fn, doc))
    return found


PUBLIC = public_callables()


@pytest.mark.parametrize("qualified", sorted(PUBLIC))
def test_every_parameter_is_documented(qualified: str) -> None:
    fn, doc = PUBLIC[qualified]
    missing = [p for p in _parameters(fn) if p not in documented_parameters(doc)]
    assert not missing, f"{qualified}: not in the docstring's Parameters: {', '.join(missing)}"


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
    modules = {name.split(".")[1] for name in PUBLIC if name.count(".") >= 2}
    assert {"model", "forcing", "symbolic"} <= modules
    assert "oscillation._facade.Methods.response" in PUBLIC  # the base of Oscillator
