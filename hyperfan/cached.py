"""``cached_property`` without the lock Python 3.11 takes on every first access.

:func:`functools.cached_property` of Python 3.8-3.11 serialises the first computation of a
cached attribute across *all* instances of a class with one lock (removed in 3.12, see
CPython issue 87634).  The traversals create hundreds of thousands of cones and triangulations
and read each cached attribute once or twice, so that lock is a measurable share of their
time; this descriptor does the same caching (the value is stored in the instance's
``__dict__``, where it shadows the descriptor from then on) without it.  hyperfan's objects are
not shared between threads while their attributes are first computed.

>>> class Circle:
...     def __init__(self, r):
...         self.r = r
...     @cached_property
...     def area_over_pi(self):
...         print("computing")
...         return self.r * self.r
>>> c = Circle(3)
>>> c.area_over_pi
computing
9
>>> c.area_over_pi
9
"""

from __future__ import annotations

import sys
from typing import Any, Callable

__all__ = ["cached_property"]

if sys.version_info >= (3, 12):  # functools' has no lock any more
    from functools import cached_property
else:

    class cached_property:  # type: ignore[no-redef]
        """A non-data descriptor computing ``func(instance)`` once and storing it in the
        instance's ``__dict__`` under the same name."""

        def __init__(self, func: Callable[[Any], Any]):
            self.func = func
            self.attrname = func.__name__
            self.__doc__ = func.__doc__
            self.__module__ = func.__module__

        def __set_name__(self, owner: type, name: str) -> None:
            self.attrname = name

        def __get__(self, instance: Any, owner: type | None = None) -> Any:
            if instance is None:
                return self
            value = instance.__dict__[self.attrname] = self.func(instance)
            return value
