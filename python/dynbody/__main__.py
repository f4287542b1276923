"""``python -m dynbody``: the command-line interface (see :mod:`dynbody.cli`)."""

import sys

from .cli import main

sys.exit(main())
