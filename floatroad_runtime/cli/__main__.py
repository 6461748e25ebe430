"""``python -m floatroad_runtime.cli`` = ``floatroad-sim``."""

import sys

from floatroad_runtime.cli import main

sys.exit(main())
