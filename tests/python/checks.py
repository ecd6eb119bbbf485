"""The python tests' one check: print ok/FAIL with what was checked, and exit 1 at the end
when any failed."""
import sys

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def finish():
    print("%d failure(s)" % len(failures))
    sys.exit(1 if failures else 0)
