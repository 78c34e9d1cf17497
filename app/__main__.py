"""`python -m app`: the same program as the `inclical` console script."""

import sys

from app.cli import main

sys.exit(main())
