#!/usr/bin/python3
"""Summarise the JUnit XML results of catkin's run_tests (GTest, rostest, rosunit).

Usage: junit_summary.py RESULTS_DIR

Prints one line per suite (passed, failed, skipped), the failure messages, and as
its last line "N passed, M failed" (plus ", K skipped" when K > 0). Exits 1 when a
test failed or errored, when a result file is unreadable, or when no test ran.

A test that crashed or wrote no result appears as catkin's MISSING-*.xml failure
placeholder and counts as failed. Each rostest .test file also counts as one test
of its own (rostest-*.xml: the launch came up and its test nodes finished), beside
the GTest cases its nodes report (rosunit-*.xml).
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def classify(case):
    """'failed', 'skipped' or 'passed' for one <testcase>."""
    if case.find("failure") is not None or case.find("error") is not None:
        return "failed"
    if (case.find("skipped") is not None or case.get("status") == "notrun"
            or case.get("result") in ("skipped", "suppressed")):
        return "skipped"
    return "passed"


def first_lines(text, n=6):
    lines = (text or "").strip().splitlines()
    return "\n      ".join(lines[:n] + (["..."] if len(lines) > n else []))


def summarise(results_dir):
    suites = []    # (label, passed, failed, skipped)
    failures = []  # (label.case, message)
    for path in sorted(results_dir.glob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            suites.append((path.stem, 0, 1, 0))
            failures.append((path.stem, "unreadable result file %s: %s" % (path, e)))
            continue
        if root.tag == "testsuites":  # GTest: one file, several suites
            members = [(path.stem + "/" + s.get("name", "?"), s) for s in root.findall("testsuite")]
            if not members:  # e.g. a GTEST_FILTER that matched nothing in this binary
                suites.append((path.stem, 0, 0, 0))
        else:
            members = [(path.stem, root)]
        for label, suite in members:
            counts = {"passed": 0, "failed": 0, "skipped": 0}
            for case in suite.iter("testcase"):
                verdict = classify(case)
                counts[verdict] += 1
                if verdict == "failed":
                    bad = case.find("failure")
                    if bad is None:
                        bad = case.find("error")
                    message = bad.get("message") or bad.text or ""
                    failures.append(("%s.%s" % (label, case.get("name", "?")), message))
            # Errors reported for the suite but not attached to any test case.
            declared = int(suite.get("failures", 0) or 0) + int(suite.get("errors", 0) or 0)
            if declared > counts["failed"]:
                failures.append((label, "%d failure(s)/error(s) reported outside any test case"
                                 % (declared - counts["failed"])))
                counts["failed"] = declared
            suites.append((label, counts["passed"], counts["failed"], counts["skipped"]))
    return suites, failures


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    results_dir = Path(argv[1])
    suites, failures = summarise(results_dir)
    for label, passed, failed, skipped in suites:
        print("  %-60s %3d passed, %d failed, %d skipped" % (label, passed, failed, skipped))
    for label, message in failures:
        print("FAILED %s:\n      %s" % (label, first_lines(message)))
    passed = sum(s[1] for s in suites)
    failed = sum(s[2] for s in suites)
    skipped = sum(s[3] for s in suites)
    if passed + failed == 0:
        print("ERROR: no test ran (no results in %s)" % results_dir)
    print("%d passed, %d failed%s" % (passed, failed, ", %d skipped" % skipped if skipped else ""))
    return 1 if failed or passed + failed == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
