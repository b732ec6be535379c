"""``python -m p3p``: the demo (see ``p3p --help`` for the command line)."""

import sys

from p3p.cli import main

sys.exit(main(sys.argv[1:]))
