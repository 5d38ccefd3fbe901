"""``python -m racemj`` = the ``racemj`` command."""

import sys

from .cli import main

sys.exit(main())
