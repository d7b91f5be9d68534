"""Runs pytest on a folder for ctest: exit 77 (ctest: skipped) with a message when
pytest is not installed; pytest's 'no tests ran' (5) is a failure, never a skip."""
import sys

try:
    import pytest
except ImportError:
    print("SKIPPED: pytest is not installed (Debian: python3-pytest; scripts/install-deps.sh installs it)")
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
