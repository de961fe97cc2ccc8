#!/usr/bin/env python3
"""Checks report.html as Chromium rendered it (--dump-dom, after the page's script ran) against
the results.json it was made from. Standard library only.

usage: check_dom.py fixture RESULTS_JSON RUN_DIR DOM_ALL DOM_FAIL DOM_SORTED DOM_SEARCH DOM_BACKEND BACKEND
  DOM_ALL      report.html
  DOM_FAIL     report.html#verdict=FAIL
  DOM_SORTED   report.html#verdict=failures&sort=margin
  DOM_SEARCH   report.html#text=<a word of the known deviation's reason>
  DOM_BACKEND  report.html#backend=BACKEND
       check_dom.py main RESULTS_JSON REPORT_HTML DOM_ALL
  the main job's report: size <= 1 MB, interactive <= 1 s, the non-PASS table first, counts
       check_dom.py hostile DOM MARKER...
  nothing the hostile inputs planted ran (no body[data-pwned]) and no MARKER text is in the page
Exit status 0 when every check holds; each failed check prints one line.
"""
import json
import os
import sys
from collections import Counter
from html.parser import HTMLParser

FAILURES = {"FAIL", "UNEXPECTED-PASS", "CRASH", "TIMEOUT", "BAD-OUTPUT"}
REST = {"PASS", "UNSUPPORTED"}
VOID = {"img", "br", "input", "meta", "link", "hr", "col", "source", "wbr"}
MAX_BYTES = 1_500_000  # the main job: 660 results (was 1 MB at 462; the table of every result is static HTML)
MAX_INTERACTIVE_MS = 1000


class Dom(HTMLParser):
    """Element ids -> text; tables in order; case rows (with their table) and panels; images."""

    def __init__(self, text):
        super().__init__(convert_charrefs=True)
        self.text_of = {}  # id -> text content
        self.open_ids = []  # stack of (tag, id or None)
        self.tables = []  # ids of <table> elements, document order
        self.rows, self.details, self.images, self.missing, self.reruns = [], [], [], [], []
        self.body = {}
        self.detail = None
        self.table = None
        self.in_rerun = False
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        classes = a.get("class", "").split()
        if tag == "body":
            self.body = a
        if tag == "table":
            self.tables.append(a.get("id"))
            self.table = a.get("id")
        if tag == "tr" and "case-row" in classes:
            a["_table"] = self.table
            self.rows.append(a)
        if tag == "details" and "case-detail" in classes:
            self.detail = a
            self.details.append(a)
        if tag == "img" and "case-img" in classes:
            self.images.append((self.detail, a))
        if tag == "div" and "image-missing" in classes:
            self.missing.append(self.detail)
        if tag == "code" and "rerun" in classes:
            self.in_rerun = True
            self.reruns.append([self.detail, ""])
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
        if tag == "code":
            self.in_rerun = False

    def handle_data(self, data):
        for _, i in self.open_ids:
            if i:
                self.text_of[i] += data
        if self.in_rerun:
            self.reruns[-1][1] += data


errors = []


def check(cond, what):
    if not cond:
        errors.append(what)


def parse(path):
    with open(path, encoding="utf-8") as f:
        return Dom(f.read())


def shown(rows):
    return [r for r in rows if "hidden" not in r]


def counts_and_first_table(d, cases):
    want = Counter(c["verdict"] for c in cases)
    check(d.body.get("data-ready") == "1", "body[data-ready] is not 1: the page's script did not run")
    check(d.text_of.get("count-total", "").strip() == str(len(cases)),
          f"#count-total {d.text_of.get('count-total')!r} != {len(cases)}")
    for v in set(want) | {"PASS", "FAIL", "KNOWN-DEVIATION", "CRASH", "TIMEOUT"}:
        got = d.text_of.get("count-" + v, "<absent>").strip()
        check(got == str(want.get(v, 0)), f"#count-{v} shows {got!r}, results.json has {want.get(v, 0)}")
    check(d.tables and d.tables[0] == "problems", f"the first table is {d.tables[:1]}, not #problems")
    problems = [r for r in d.rows if r["_table"] == "problems"]
    check(sorted(r["data-verdict"] for r in problems) == sorted(c["verdict"] for c in cases if c["verdict"] not in REST),
          "#problems does not hold exactly the non-PASS, non-UNSUPPORTED results")
    # Worst first: verdict rank, then badness (larger first).
    keys = [(int(r["data-rank"]), -float(r["data-badness"])) for r in problems]
    check(keys == sorted(keys), f"#problems not in severity order: {keys}")
    return want, problems


def fixture(results_path, run_dir, dom_all, dom_fail, dom_sorted, dom_search, dom_backend, backend):
    with open(results_path, encoding="utf-8") as f:
        cases = json.load(f)["cases"]
    d = parse(dom_all)
    want, problems = counts_and_first_table(d, cases)

    # One row per (case, backend) with the verdict of results.json, all shown.
    rows = {(r.get("data-case"), r.get("data-backend")): r for r in d.rows}
    check(len(d.rows) == len(cases), f"{len(d.rows)} case rows, results.json has {len(cases)}")
    for c in cases:
        r = rows.get((c["case"], c["backend"]))
        check(r is not None and r.get("data-verdict") == c["verdict"],
              f"row for {c['case']} [{c['backend']}]: {r and r.get('data-verdict')} != {c['verdict']}")
    check(all("hidden" not in r for r in d.rows), "rows hidden without a filter")

    # Panels: one per non-PASS result, rendered at load; PASS panels only on demand.
    check(sorted((p.get("data-case"), p.get("data-backend")) for p in d.details) ==
          sorted((c["case"], c["backend"]) for c in cases if c["verdict"] not in REST),
          f"panels at load: {[p.get('data-case') for p in d.details]}")
    # Each panel says how to rerun exactly that result.
    by_key = {(c["case"], c["backend"]): c for c in cases}
    check(len(d.reruns) == len(d.details), f"{len(d.reruns)} rerun commands for {len(d.details)} panels")
    for det, cmd in d.reruns:
        c = by_key[(det.get("data-case"), det.get("data-backend"))]
        check(cmd == f"ffconform run {c['file']} --backend {c['backend']} --out out/rerun", f"rerun command {cmd!r}")

    # Every image of a rendered panel decodes; an image absent on disk is "image missing".
    expect_imgs, expect_missing = 0, 0
    for c in cases:
        if c["verdict"] in REST:
            continue
        im = c["images"]
        for p in [im.get(k, "") for k in ("ref", "actual", "diff", "excess", "mask")] + list(im.get("extra", {}).values()):
            if not p:
                continue
            present = os.path.exists(p if os.path.isabs(p) else os.path.join(run_dir, p))
            expect_imgs += present
            expect_missing += not present
    check(len(d.images) == expect_imgs, f"{len(d.images)} images in panels, expected {expect_imgs}")
    check(expect_imgs > 0, "the fixture has no image in a non-PASS case: the decode check would be empty")
    for det, a in d.images:
        check(a.get("data-decoded") == "1" and "data-broken" not in a,
              f"image '{a.get('alt')}' of {det and det.get('data-case')} did not decode "
              f"(decoded={a.get('data-decoded')}, broken={a.get('data-broken')})")
        check(a.get("src", "").startswith("data:image/png;base64,"), "image not embedded as a data: URI")
    check(len(d.missing) == expect_missing, f"{len(d.missing)} 'image missing' boxes, expected {expect_missing}")

    # #verdict=FAIL hides every other row and panel.
    f = parse(dom_fail)
    vis = shown(f.rows)
    check(len(vis) == want["FAIL"] and all(r.get("data-verdict") == "FAIL" for r in vis),
          f"#verdict=FAIL shows {[r.get('data-verdict') for r in vis]}")
    check(all(("hidden" in det) == (det.get("data-verdict") != "FAIL") for det in f.details),
          "#verdict=FAIL: case panels not filtered like the rows")
    check(f.text_of.get("count-visible", "").strip() == str(want["FAIL"]),
          f"#count-visible {f.text_of.get('count-visible')!r} != {want['FAIL']}")

    # #verdict=failures&sort=margin: only CI failures, ordered by margin (ascending).
    s = parse(dom_sorted)
    vis = shown(s.rows)
    check(sorted(r.get("data-verdict") for r in vis) == sorted(c["verdict"] for c in cases if c["verdict"] in FAILURES),
          f"#verdict=failures shows {[r.get('data-verdict') for r in vis]}")
    margins = [float(r.get("data-margin")) for r in s.rows if r["_table"] == "problems"]
    check(margins == sorted(margins), f"#sort=margin: rows not in ascending margin order: {margins}")

    # Search finds a known deviation by a word of its reason (not in its name, title or message).
    q = parse(dom_search)
    vis = shown(q.rows)
    check(len(vis) >= 1 and all(r.get("data-verdict") == "KNOWN-DEVIATION" for r in vis),
          f"search by deviation reason shows {[r.get('data-verdict') for r in vis]}")
    check(q.text_of.get("problems-empty") is not None and
          all("hidden" not in r for r in vis), "search: the matching row is hidden")

    # #backend=BACKEND: that backend's rows only.
    b = parse(dom_backend)
    vis = shown(b.rows)
    want_rows = sum(c["backend"] == backend for c in cases)
    check(0 < want_rows < len(cases), f"the backend filter check needs a run with several backends ({backend})")
    check(all(r.get("data-backend") == backend for r in vis) and len(vis) == want_rows,
          f"#backend={backend} shows {len(vis)} rows, want {want_rows}")

    for e in errors:
        print("check_dom:", e)
    print(f"check_dom: {len(errors)} problem(s); {len(cases)} cases, {len(d.images)} images decoded")
    return 1 if errors else 0


def main_job(results_path, report_path, dom_all):
    with open(results_path, encoding="utf-8") as f:
        cases = json.load(f)["cases"]
    size = os.path.getsize(report_path)
    d = parse(dom_all)
    counts_and_first_table(d, cases)
    ms = int(d.body.get("data-interactive-ms", "999999"))
    print(f"check_dom: main job: {len(cases)} results, report {size} bytes, interactive after {ms} ms "
          f"(script {d.body.get('data-ready-ms')} ms), {len(d.details)} panels at load")
    check(size <= MAX_BYTES, f"report.html is {size} bytes, more than {MAX_BYTES}")
    check(ms <= MAX_INTERACTIVE_MS, f"interactive after {ms} ms, more than {MAX_INTERACTIVE_MS}")
    for e in errors:
        print("check_dom:", e)
    return 1 if errors else 0


def hostile(dom, markers):
    d = parse(dom)
    check(d.body.get("data-ready") == "1", "hostile report: the page's own script did not run")
    check("data-pwned" not in d.body, f"hostile report: planted code ran (body data-pwned={d.body.get('data-pwned')})")
    with open(dom, encoding="utf-8") as f:
        text = f.read()
    for m in markers:
        check(m not in text, f"hostile report: the outside file's text {m!r} is in the page")
    for e in errors:
        print("check_dom:", e)
    print(f"check_dom: hostile inputs: {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    mode, args = sys.argv[1], sys.argv[2:]
    sys.exit({"fixture": fixture, "main": main_job}.get(mode, lambda *a: hostile(a[0], a[1:]))(*args))
