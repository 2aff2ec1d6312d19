"""``python -m polarcad``: the same as the ``polarcad`` command."""

import sys

from polarcad.tools.cli import main

sys.exit(main())
