"""The named checks of a test script, each run once: "ok NAME (note)" or "FAIL NAME: reason" per
check, then "N passed, M failed"; the exit status is 1 if anything failed. A check returns a
note (or None) and raises `Failure` with its reason; any other exception fails it with the
traceback, so that nothing passes by crashing."""
import time
import traceback


class Failure(Exception):
    pass


def run_checks(checks):
    """checks: (name, callable) pairs. Returns the exit status."""
    start = time.time()
    passed = failed = 0
    for name, check in checks:
        try:
            note = check()
            print("ok", name + (" (%s)" % note if note else ""))
            passed += 1
        except Failure as e:
            print("FAIL %s: %s" % (name, e))
            failed += 1
        except Exception:
            print("FAIL %s: %s" % (name, traceback.format_exc()))
            failed += 1
    print("# %.1f s" % (time.time() - start))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0
