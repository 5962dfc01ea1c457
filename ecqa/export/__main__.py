"""``python -m ecqa.export``: the same command as ``ecqa export``."""

import sys

from ecqa.export import main

sys.exit(main())
