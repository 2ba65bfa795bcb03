#!/usr/bin/env python3
"""Reads ctest's JUnit output and says what ran.

Usage: ctest-verdict.py JUNIT_XML [RERUN_JUNIT_XML]
Prints the counts, every test that failed and every test that did not run
(skipped, e.g. exit 77 of a netns suite without root, or disabled). With a
second file (ctest --rerun-failed, run once, one test at a time), a test that
failed and then passed is listed as flaky by name and counts as passed.
Exit 1 when a test failed (after its rerun), when no test ran, or when any did
not run unless UMBRA_ALLOW_SKIPS=1: a suite that did not run is not a pass.
"""
import os
import sys
import xml.etree.ElementTree as ET


def read_cases(path):
    try:
        return ET.parse(path).getroot().findall("testcase")
    except (OSError, ET.ParseError) as error:
        print(f"ctest-verdict: cannot read {path}: {error}", file=sys.stderr)
        return None


def did_not_run(case) -> bool:
    return case.get("status") in ("notrun", "disabled") or case.find("skipped") is not None


def main() -> int:
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    cases = read_cases(sys.argv[1])
    if cases is None:
        return 1
    rerun_passed = set()
    if len(sys.argv) == 3:
        rerun = read_cases(sys.argv[2])
        if rerun is None:
            return 1
        rerun_passed = {c.get("name") for c in rerun if c.get("status") == "run" and not did_not_run(c)}
    not_run = [c.get("name") for c in cases if did_not_run(c)]
    failed_once = [c.get("name") for c in cases if c.get("status") == "fail"]
    flaky = [name for name in failed_once if name in rerun_passed]
    failed = [name for name in failed_once if name not in rerun_passed]
    passed = len(cases) - len(not_run) - len(failed)
    print(f"ctest: {len(cases)} tests, {passed} passed ({len(flaky)} only on a rerun), "
          f"{len(failed)} failed, {len(not_run)} did not run")
    for name in failed:
        print(f"  failed: {name}")
    for name in flaky:
        print(f"  flaky (failed, then passed on its rerun): {name}")
    for name in not_run:
        print(f"  did not run: {name}")
    if not cases:
        print("ctest-verdict: no test ran (a mistyped label?)", file=sys.stderr)
        return 1
    if failed:
        return 1
    if not_run and os.environ.get("UMBRA_ALLOW_SKIPS") != "1":
        print(f"ctest-verdict: {len(not_run)} required tests did not run; run as root with every tool "
              "installed, or set UMBRA_ALLOW_SKIPS=1 to accept it", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
