"""The one fan builder: maximal cones registered by their facets as a traversal finds them.

Every traversal (the plain breadth-first one, the orbits of a symmetry group, the assembly of
reverse-search records, the planar one) hands its maximal cones to a :class:`FanBuilder`:
each cone's rays get global indices (in order of discovery), each facet becomes the set of
its rays' indices and is registered with the cones having it.  The fan axioms say a facet
lies in at most two maximal cones, so a third is an :class:`InternalError` at once (the
cones found do not form a fan), and a complete fan has every facet off the support's
boundary in exactly two (:meth:`FanBuilder.check_closed`).  At the end the fan is numbered
canonically (:meth:`FanBuilder.numbering`): rays sorted, maximal cones sorted by their ray
indices, so that the same fan gets the same numbers however it was traversed.

>>> builder = FanBuilder()
>>> builder.add([(1, 0), (0, 1)], [[0], [1]]), builder.add([(0, 1), (-1, 0)], [[0], [1]])
(0, 1)
>>> builder.owners[frozenset({1})][1]  # the ray (0, 1) is a facet of both
[0, 1]
>>> builder.check_closed(lambda k, i: builder.facet_keys[k][i] in ({0}, {2}))  # the outer rays: the boundary
>>> numbering = builder.numbering()
>>> numbering.rays, [numbering.cone_rays(k) for k in numbering.cone_order]
([(-1, 0), (0, 1), (1, 0)], [(0, 1), (1, 2)])
"""

from __future__ import annotations

from typing import Any, Callable, Iterable, Optional, Sequence

from ..errors import InternalError
from .face_lattice import bit_indices

__all__ = ["FanBuilder", "Numbering"]

IntVector = tuple[int, ...]


class FanBuilder:
    """Maximal cones registered by facet (see the module docstring).

    ``owners`` maps a facet (its global ray indices) to ``(the same set, the cones having
    it)``: one set object per facet, shared by its two cones.  ``ray_lists[k]`` are cone
    ``k``'s global ray indices in the order its rays were given, ``facet_keys[k]`` its
    facets' sets in the order its facets were given.
    """

    __slots__ = ("ray_index", "ray_lists", "facet_keys", "owners", "_cone_of")

    def __init__(self) -> None:
        self.ray_index: dict[IntVector, int] = {}
        self.ray_lists: list[tuple[int, ...]] = []
        self.facet_keys: list[list[frozenset[int]]] = []
        self.owners: dict[frozenset[int], tuple[frozenset[int], list[int]]] = {}
        self._cone_of: dict[tuple[int, ...], int] = {}

    def __len__(self) -> int:
        return len(self.ray_lists)

    def add(self, rays: Sequence[IntVector], facets: Iterable[Iterable[int]]) -> int:
        """Register a maximal cone by its rays and its facets (each as indices into ``rays``);
        its index.  A cone with the same rays as a known one is an :class:`InternalError`."""
        ray_index = self.ray_index
        ids = tuple([ray_index.setdefault(r, len(ray_index)) for r in rays])
        return self._register(ids, [frozenset([ids[j] for j in local]) for local in facets])

    def add_masks(self, rays: Sequence[IntVector], masks: Iterable[int]) -> int:
        """:meth:`add` with each facet as a bit mask over ``rays`` (what :class:`~.cone.Cone`
        keeps): the plain traversal's path."""
        ray_index = self.ray_index
        ids = tuple([ray_index.setdefault(r, len(ray_index)) for r in rays])
        return self._register(ids, [frozenset([ids[j] for j in bit_indices(mask)]) for mask in masks])

    def _register(self, ids: tuple[int, ...], facets: list[frozenset[int]]) -> int:
        index = len(self.ray_lists)
        name = tuple(sorted(ids))
        if self._cone_of.setdefault(name, index) != index:
            raise InternalError("a maximal cone was found twice: the traversal does not visit each cone once")
        self.ray_lists.append(ids)
        owners = self.owners
        keys = []
        for key in facets:
            key, having = owners.setdefault(key, (key, []))
            keys.append(key)
            having.append(index)
            if len(having) > 2:
                raise InternalError("three maximal cones share a facet: the cones found do not form a fan")
        self.facet_keys.append(keys)
        return index

    def find(self, rays: Iterable[IntVector]) -> Optional[int]:
        """The index of the known maximal cone with these rays, ``None`` if there is none."""
        get = self.ray_index.get
        ids = []
        for r in rays:
            i = get(r)
            if i is None:
                return None
            ids.append(i)
        return self._cone_of.get(tuple(sorted(ids)))

    def others(self, cone: int, facet: int) -> list[int]:
        """The other known cones having facet number ``facet`` of ``cone``."""
        return [c for c in self.owners[self.facet_keys[cone][facet]][1] if c != cone]

    def neighbour(self, cone: int, facet: int) -> Optional[int]:
        """The cone across facet number ``facet`` of ``cone``, ``None`` if none is known."""
        for c in self.owners[self.facet_keys[cone][facet]][1]:
            if c != cone:
                return c
        return None

    def check_closed(self, in_boundary: Callable[[int, int], Any] | None = None) -> None:
        """Every facet lies in exactly two of the cones registered, except those for which
        ``in_boundary(cone, facet number)`` is true (the support's boundary; none for a
        complete fan), which lie in one: the cones are closed under crossing facets, so
        they are the whole fan (its support is convex and full-dimensional)."""
        for k, keys in enumerate(self.facet_keys):
            for i, key in enumerate(keys):
                having = len(self.owners[key][1])
                boundary = in_boundary is not None and in_boundary(k, i)
                if having != (1 if boundary else 2):
                    raise InternalError(
                        f"a{' boundary' if boundary else 'n interior'} facet lies in {having} of the maximal cones found, "
                        f"not {1 if boundary else 2}: the traversal missed cones or the cones do not form a fan"
                    )

    def numbering(self, ray_key: Callable[[IntVector], Any] | None = None) -> "Numbering":
        """The canonical numbering: rays sorted (by ``ray_key`` of the registered vector if
        given), cones sorted by their sorted new ray indices."""
        old_rays = [None] * len(self.ray_index)
        for r, i in self.ray_index.items():
            old_rays[i] = r
        keys = old_rays if ray_key is None else [ray_key(r) for r in old_rays]
        order = sorted(range(len(old_rays)), key=keys.__getitem__)
        new_of_old = [0] * len(order)
        for new, old in enumerate(order):
            new_of_old[old] = new
        cone_keys = [tuple(sorted([new_of_old[i] for i in ids])) for ids in self.ray_lists]
        cone_order = sorted(range(len(cone_keys)), key=cone_keys.__getitem__)
        new_cone = [0] * len(cone_order)
        for new, old in enumerate(cone_order):
            new_cone[old] = new
        return Numbering([old_rays[i] for i in order], [keys[i] for i in order], new_of_old, cone_keys, cone_order, new_cone, self)


class Numbering:
    """The canonical numbering of a :class:`FanBuilder`'s cones and rays.

    ``rays``: the registered ray vectors in the new order (``keys`` their sort keys);
    ``new_of_old[i]``: the new index of ray ``i``; ``cone_order``: old cone indices in the
    new order; ``new_cone[k]``: the new index of cone ``k``.
    """

    __slots__ = ("rays", "keys", "new_of_old", "_cone_keys", "cone_order", "new_cone", "_builder", "_renamed")

    def __init__(self, rays, keys, new_of_old, cone_keys, cone_order, new_cone, builder: FanBuilder):
        self.rays: list[IntVector] = rays
        self.keys: list[Any] = keys
        self.new_of_old: list[int] = new_of_old
        self._cone_keys = cone_keys
        self.cone_order: list[int] = cone_order
        self.new_cone: list[int] = new_cone
        self._builder = builder
        self._renamed: dict[frozenset[int], frozenset[int]] = {}

    def cone_rays(self, old: int) -> tuple[int, ...]:
        """Cone ``old``'s new ray indices, sorted."""
        return self._cone_keys[old]

    def local_rays(self, old: int) -> tuple[int, ...]:
        """Cone ``old``'s new ray indices in the order its rays were registered."""
        new = self.new_of_old
        return tuple([new[i] for i in self._builder.ray_lists[old]])

    def facet(self, old: int, facet: int) -> frozenset[int]:
        """Facet number ``facet`` of cone ``old`` with new ray indices; asked for from its
        second cone, the same set object as from its first (and then forgotten)."""
        key = self._builder.facet_keys[old][facet]
        renamed = self._renamed
        if key in renamed:
            return renamed.pop(key)
        new = self.new_of_old
        result = renamed[key] = frozenset([new[i] for i in key])
        return result

    def neighbour(self, old: int, facet: int) -> Optional[int]:
        """The new index of the cone across facet number ``facet`` of cone ``old``."""
        other = self._builder.neighbour(old, facet)
        return None if other is None else self.new_cone[other]
