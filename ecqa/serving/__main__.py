import sys

from ecqa.serving import main

sys.exit(main())
