"""``python -m hyperfan`` is the same entry point as the ``hyperfan`` console script."""

import sys

from .cli.main import main

sys.exit(main())
