"""The standard surfaces, public: ``hyperfan.library`` (defined in :mod:`hyperfan.surface.library`).

>>> from hyperfan.library import hexagonal_torus
>>> hexagonal_torus().num_punctures
3
"""

from .surface.library import *  # noqa: F401,F403
from .surface.library import __all__  # noqa: F401
