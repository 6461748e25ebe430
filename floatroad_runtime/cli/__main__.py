"""``python -m floatroad_runtime.cli``: the same as ``floatroad-sim``."""

import sys

from floatroad_runtime.cli import main

sys.exit(main())
