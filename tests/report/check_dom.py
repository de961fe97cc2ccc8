#!/usr/bin/env python3
"""Checks report.html as Chromium rendered it (--dump-dom, after the page's script ran) against
the results.json it was made from. Standard library only.

usage: check_dom.py RESULTS_JSON RUN_DIR DOM_ALL DOM_FAIL DOM_SORTED
  DOM_ALL     report.html
  DOM_FAIL    report.html#verdict=FAIL
  DOM_SORTED  report.html#verdict=failures&sort=margin
Exit status 0 when every check holds; each failed check prints one line.
"""
import json
import os
import sys
from collections import Counter
from html.parser import HTMLParser

FAILURES = {"FAIL", "UNEXPECTED-PASS", "CRASH", "TIMEOUT", "BAD-OUTPUT"}
VERDICTS = ["PASS", "FAIL", "KNOWN-DEVIATION", "UNEXPECTED-PASS", "CRASH", "TIMEOUT", "UNSUPPORTED", "BAD-OUTPUT"]
VOID = {"img", "br", "input", "meta", "link", "hr", "col", "source", "wbr"}


class Dom(HTMLParser):
    """Element ids -> text; case rows and details (attributes); images with their case detail."""

    def __init__(self, text):
        super().__init__(convert_charrefs=True)
        self.text_of = {}  # id -> text content
        self.open_ids = []  # stack of (tag, id or None)
        self.rows, self.details, self.images, self.missing = [], [], [], []
        self.body = {}
        self.detail = None
        self.detail_depth = 0
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        if tag == "tr" and "case-row" in a.get("class", "").split():
            self.rows.append(a)
        if tag == "details" and "case-detail" in a.get("class", "").split():
            self.detail = a
            self.details.append(a)
        if tag == "img" and "case-img" in a.get("class", "").split():
            self.images.append((self.detail, a))
        if tag == "div" and "image-missing" in a.get("class", "").split():
            self.missing.append(self.detail)
        if tag not in VOID:
            self.open_ids.append((tag, a.get("id")))
            if a.get("id"):
                self.text_of[a["id"]] = ""

    def handle_endtag(self, tag):
        while self.open_ids:
            t, _ = self.open_ids.pop()
            if t == tag:
                break
        if tag == "details":
            self.detail = None

    def handle_data(self, data):
        for _, i in self.open_ids:
            if i:
                self.text_of[i] += data


errors = []


def check(cond, what):
    if not cond:
        errors.append(what)


def parse(path):
    with open(path, encoding="utf-8") as f:
        return Dom(f.read())


def main():
    results_path, run_dir, dom_all, dom_fail, dom_sorted = sys.argv[1:6]
    with open(results_path, encoding="utf-8") as f:
        cases = json.load(f)["cases"]
    want = Counter(c["verdict"] for c in cases)

    # 1. The script ran; summary counts as results.json has them.
    d = parse(dom_all)
    check(d.body.get("data-ready") == "1", "body[data-ready] is not 1: the page's script did not run")
    check(d.text_of.get("count-total", "").strip() == str(len(cases)),
          f"#count-total {d.text_of.get('count-total')!r} != {len(cases)}")
    for v in VERDICTS:
        got = d.text_of.get("count-" + v, "<absent>").strip()
        check(got == str(want.get(v, 0)), f"#count-{v} shows {got!r}, results.json has {want.get(v, 0)}")

    # 2. One row per (case, backend) with the verdict of results.json, all shown.
    rows = {(r.get("data-case"), r.get("data-backend")): r for r in d.rows}
    check(len(d.rows) == len(cases), f"{len(d.rows)} case rows, results.json has {len(cases)}")
    for c in cases:
        r = rows.get((c["case"], c["backend"]))
        check(r is not None and r.get("data-verdict") == c["verdict"],
              f"row for {c['case']} [{c['backend']}]: {r and r.get('data-verdict')} != {c['verdict']}")
    check(all("hidden" not in r for r in d.rows), "rows hidden without a filter")

    # 3. Every image of a non-PASS case decodes; an image file absent on disk is "image missing".
    expect_imgs, expect_missing = 0, 0
    for c in cases:
        for p in (c["images"][k] for k in ("ref", "actual", "diff", "mask")):
            if not p:
                continue
            present = os.path.exists(p if os.path.isabs(p) else os.path.join(run_dir, p))
            if c["verdict"] != "PASS":
                expect_imgs += present
            expect_missing += not present
    failing_imgs = [(det, a) for det, a in d.images if det and det.get("data-verdict") != "PASS"]
    check(len(failing_imgs) == expect_imgs, f"{len(failing_imgs)} images in non-PASS cases, expected {expect_imgs}")
    check(expect_imgs > 0, "the fixture has no image in a non-PASS case: the decode check would be empty")
    for det, a in failing_imgs:
        check(a.get("data-decoded") == "1" and "data-broken" not in a,
              f"image '{a.get('alt')}' of {det.get('data-case')} did not decode "
              f"(decoded={a.get('data-decoded')}, broken={a.get('data-broken')})")
        check(a.get("src", "").startswith("data:image/png;base64,"), "image not embedded as a data: URI")
    check(len(d.missing) == expect_missing, f"{len(d.missing)} 'image missing' boxes, expected {expect_missing}")
    check(all(a.get("data-broken") is None for _, a in d.images), "some image is marked broken")

    # 4. #verdict=FAIL hides every other row and detail.
    f = parse(dom_fail)
    shown = [r for r in f.rows if "hidden" not in r]
    check(len(shown) == want["FAIL"] and all(r.get("data-verdict") == "FAIL" for r in shown),
          f"#verdict=FAIL shows {[r.get('data-verdict') for r in shown]}")
    check(all(("hidden" in det) == (det.get("data-verdict") != "FAIL") for det in f.details),
          "#verdict=FAIL: case details not filtered like the rows")
    check(f.text_of.get("count-visible", "").strip() == str(want["FAIL"]),
          f"#count-visible {f.text_of.get('count-visible')!r} != {want['FAIL']}")

    # 5. #verdict=failures&sort=margin: only CI failures, ordered by margin (ascending).
    s = parse(dom_sorted)
    shown = [r for r in s.rows if "hidden" not in r]
    check(sorted(r.get("data-verdict") for r in shown) == sorted(c["verdict"] for c in cases if c["verdict"] in FAILURES),
          f"#verdict=failures shows {[r.get('data-verdict') for r in shown]}")
    margins = [float(r.get("data-margin")) for r in s.rows]
    check(margins == sorted(margins), f"#sort=margin: rows not in ascending margin order: {margins}")

    for e in errors:
        print("check_dom:", e)
    print(f"check_dom: {len(errors)} problem(s); {len(cases)} cases, {len(failing_imgs)} images decoded")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
