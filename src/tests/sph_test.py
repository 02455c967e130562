"""What the command-line tests (src/tests/test_*.py, run by Debian's /usr/bin/python3) share:
checks that collect failures instead of stopping at the first, and fresh scratch folders."""
import shutil
import sys

failures = []


def check(ok, what):
    """Record `what` as a failure unless ok (the test goes on)."""
    if not ok:
        failures.append(what)
        print("FAILED:", what)


def fresh(work, name):
    """An empty folder work/name (removed first if it was there; made by the program that writes it)."""
    d = work / name
    shutil.rmtree(d, ignore_errors=True)
    return d


def finish(test):
    """The test's last line and exit code: 1 if any check failed."""
    print(test + ":", "FAILED " + str(len(failures)) if failures else "all passed")
    sys.exit(1 if failures else 0)
