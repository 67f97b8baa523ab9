import sys

from .classroom import main

sys.exit(main())
