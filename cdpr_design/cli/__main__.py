"""``python -m cdpr_design.cli``: the same as ``cdpr-design``."""

import sys

from . import main

sys.exit(main())
