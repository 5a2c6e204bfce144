"""``python -m cdpr_design.cli``: the same as ``cdpr-design``."""

import sys

from . import main

if __name__ == "__main__":
    sys.exit(main())
