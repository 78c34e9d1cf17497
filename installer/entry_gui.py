"""Entry point of the windowed program on Windows (no console): `inclical gui` with its options."""

import sys

from app.cli import main

if __name__ == "__main__":
    sys.exit(main(["gui", *sys.argv[1:]]))
