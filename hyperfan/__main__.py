"""``python -m hyperfan`` is the same entry point as the ``hyperfan`` console script."""

from .cli.main import run

run()
