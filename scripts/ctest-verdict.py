#!/usr/bin/env python3
"""Reads ctest's JUnit output and says what ran.

Usage: ctest-verdict.py JUNIT_XML
Prints the counts and every test that did not run (skipped, e.g. exit 77 of a
netns suite without root, or disabled). Exit 1 when no test ran, or when any
did not run unless UMBRA_ALLOW_SKIPS=1: a suite that did not run is not a pass.
Failures are ctest's own verdict; they are only counted here.
"""
import os
import sys
import xml.etree.ElementTree as ET


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        suite = ET.parse(sys.argv[1]).getroot()
    except (OSError, ET.ParseError) as error:
        print(f"ctest-verdict: cannot read {sys.argv[1]}: {error}", file=sys.stderr)
        return 1
    cases = suite.findall("testcase")
    not_run = [c.get("name") for c in cases
               if c.get("status") in ("notrun", "disabled") or c.find("skipped") is not None]
    failed = [c.get("name") for c in cases if c.get("status") == "fail"]
    passed = len(cases) - len(not_run) - len(failed)
    print(f"ctest: {len(cases)} tests, {passed} passed, {len(failed)} failed, {len(not_run)} did not run")
    for name in not_run:
        print(f"  did not run: {name}")
    if not cases:
        print("ctest-verdict: no test ran (a mistyped label?)", file=sys.stderr)
        return 1
    if not_run and os.environ.get("UMBRA_ALLOW_SKIPS") != "1":
        print(f"ctest-verdict: {len(not_run)} required tests did not run; run as root with every tool "
              "installed, or set UMBRA_ALLOW_SKIPS=1 to accept it", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
