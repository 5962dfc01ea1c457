import sys

from ecqa.cli import main

sys.exit(main())
