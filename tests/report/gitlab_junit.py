#!/usr/bin/env python3
"""Reads junit.xml the way GitLab's JUnit parser does (lib/gitlab/ci/parsers/test/junit.rb): every
<testcase> under any <testsuite>; status from its first child among failure, error, skipped; for a
failed or errored test the attachment is the FIRST [[ATTACHMENT|path]] in <system-out>, resolved
from the JUnit file's folder; a skipped test shows its message. Then checks what the merge-request
widget would show. Standard library only.

usage: gitlab_junit.py JUNIT_XML [--failed CASE_STEM BACKEND] [--skipped CASE_STEM BACKEND REASON]
Exit 0 when every check holds.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

ATTACHMENT = re.compile(r"\[\[ATTACHMENT\|(?P<path>.+?)\]\]")


def parse(path):
    tests = []
    for suite in ET.parse(path).getroot().iter("testsuite"):
        for tc in suite.findall("testcase"):
            t = {"suite": suite.get("name"), "classname": tc.get("classname"), "name": tc.get("name"),
                 "status": "success", "attachment": None, "output": ""}
            out = tc.findtext("system-out") or ""
            for tag, status in (("failure", "failed"), ("error", "error"), ("skipped", "skipped")):
                e = tc.find(tag)
                if e is not None:
                    t["status"] = status
                    t["output"] = e.get("message") or e.text or ""
                    if status != "skipped":
                        m = ATTACHMENT.search(out)
                        t["attachment"] = m.group("path") if m else None
                    break
            tests.append(t)
    return tests


def main():
    path = sys.argv[1]
    tests, errors = parse(path), []
    folder = os.path.dirname(os.path.abspath(path))
    args = sys.argv[2:]
    while args:
        kind, stem, backend = args[0], args[1], args[2]
        found = [t for t in tests if t["name"] == stem and t["suite"] == backend]
        if len(found) != 1:
            errors.append(f"{stem} [{backend}]: {len(found)} test cases")
            args = args[3 + (kind == "--skipped"):]
            continue
        t = found[0]
        if not t["classname"].startswith(backend + "."):
            errors.append(f"classname {t['classname']!r} does not start with the backend")
        if kind == "--failed":
            a = t["attachment"]
            if t["status"] != "failed":
                errors.append(f"{stem}: status {t['status']}, want failed")
            elif not a or not a.endswith(".diff.png"):
                errors.append(f"{stem}: first attachment {a!r} is not the difference image")
            elif ":" in a or os.path.isabs(a) or not os.path.isfile(os.path.join(folder, a)):
                errors.append(f"{stem}: attachment {a!r} is not a file relative to {folder} free of ':'")
            args = args[3:]
        else:
            reason = args[3]
            if t["status"] != "skipped" or t["output"] != "known deviation: " + reason:
                errors.append(f"{stem}: {t['status']} {t['output']!r}, want skipped 'known deviation: {reason}'")
            args = args[4:]
    for e in errors:
        print("gitlab_junit:", e)
    counts = {s: sum(t["status"] == s for t in tests) for s in ("success", "failed", "error", "skipped")}
    print(f"gitlab_junit: {len(tests)} tests {counts}; {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
