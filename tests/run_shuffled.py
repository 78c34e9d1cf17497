"""Run the whole test tree in one pytest process with its files in a shuffled order.

    python tests/run_shuffled.py [--seed N] [pytest options...]

The tests must pass in any order and in one process (tests/conftest.py gives each test its own
folders and fails one that leaks); this is the check. The seed is printed, so a failing order
can be run again. No plugin is needed: pytest runs files in the order they are named.
"""

from __future__ import annotations

import random
import subprocess
import sys
from pathlib import Path

TESTS = Path(__file__).resolve().parent


def shuffled_files(seed: int) -> list[str]:
    files = sorted(
        str(p.relative_to(TESTS.parent)) for p in TESTS.rglob("test_*.py") if "bench" not in p.relative_to(TESTS).parts
    )
    random.Random(seed).shuffle(files)
    return files


def main(argv: list[str]) -> int:
    seed = random.randrange(1 << 16)
    if argv[:1] == ["--seed"]:
        seed, argv = int(argv[1]), argv[2:]
    files = shuffled_files(seed)
    print(f"run_shuffled: seed {seed}, {len(files)} files: {' '.join(files)}", flush=True)
    return subprocess.call([sys.executable, "-m", "pytest", *argv, *files], cwd=TESTS.parent)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
