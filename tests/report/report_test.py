"""quatview test's outputs from results documents (src/suite/suite_report.h), through
suite_report_tool: python3 report_test.py TOOL OUT CASE, CASE one of
  junit    JUnit XML as CI reads it: one testsuite, one testcase per case, <failure> for fail and new,
           <error> for error, hostile text escaped (strict XML parser); a bad document is refused with
           the place named and leaves the old file.
  page     index.html: every case with verdict and metric vs threshold, failed first, errors and new
           before passes, relative links to images that exist, no network, every string escaped.
  merge    three shards joined: cases sorted, summary recomputed, images copied into the merged report.
  refused  duplicate case names (both files named), a missing shard, another suite, images outside.
Each check runs on a deliberately broken twin too, and must report it."""
import argparse
import html.parser
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_documents as sd  # noqa: E402


class CheckFailed(Exception):
    pass


def expect(condition, what):
    if not condition:
        raise CheckFailed(what)


def tool(*args, code=0):
    r = subprocess.run([TOOL] + list(args), capture_output=True, text=True, timeout=60)
    if r.returncode != code:
        raise CheckFailed("%s: exit %d, not %d\n%s%s" % (" ".join(args), r.returncode, code, r.stdout, r.stderr))
    return r


def must_fail(check, *args):
    """The failing twin: `check` on broken input must raise CheckFailed."""
    try:
        check(*args)
    except CheckFailed as e:
        return str(e)
    raise CheckFailed("%s passed on a deliberately broken input" % check.__name__)


# ---- JUnit ----
def check_junit(path, cases, suite):
    root = ET.parse(path).getroot()  # expat: refuses what XML 1.0 does not allow
    expect(root.tag == "testsuites", "root <%s>, not <testsuites>" % root.tag)
    suites = root.findall("testsuite")
    expect(len(suites) == 1, "%d testsuites, not 1" % len(suites))
    ts = suites[0]
    expect(ts.get("name") == suite, "testsuite name %r, not %r" % (ts.get("name"), suite))
    fails = sum(c["verdict"] in ("fail", "new") for c in cases)
    errors = sum(c["verdict"] == "error" for c in cases)
    for node in (root, ts):
        expect((node.get("tests"), node.get("failures"), node.get("errors")) == (str(len(cases)), str(fails), str(errors)),
               "%s counts %s" % (node.tag, node.attrib))
    testcases = ts.findall("testcase")
    expect([t.get("name") for t in testcases] == [c["name"] for c in cases], "testcase names %s" % [t.get("name") for t in testcases])
    for t, c in zip(testcases, cases):
        expect(t.get("classname") == suite, "%s: classname %r" % (c["name"], t.get("classname")))
        expect(abs(float(t.get("time")) - c["seconds"]) < 1e-3, "%s: time %s" % (c["name"], t.get("time")))
        children = [e.tag for e in t]
        want = {"pass": [], "fail": ["failure"], "new": ["failure"], "error": ["error"]}[c["verdict"]]
        expect(children == want, "%s (%s): children %s, not %s" % (c["name"], c["verdict"], children, want))
        if want:
            e = t[0]
            # XML 1.0 cannot carry U+0001: it becomes U+FFFD; the rest comes back as it was.
            expect(e.get("message") == c["message"].replace("\u0001", "\ufffd"), "%s: message %r" % (c["name"], e.get("message")))
            expect(e.get("type") == c["verdict"], "%s: type %r" % (c["name"], e.get("type")))
            expect("model: " + c["model"] in (e.text or ""), "%s: body %r lacks the model" % (c["name"], e.text))


def junit(out):
    cases = sd.standard_cases()
    doc = sd.write_document(os.path.join(out, "run"), cases)
    xml_path = os.path.join(out, "junit.xml")
    tool("junit", doc, xml_path)
    check_junit(xml_path, cases, sd.HOSTILE_SUITE)
    print(open(xml_path).read())
    # Twins: the check must see a case counted as passing, a wrong message, a lost escape.
    text = open(xml_path).read()
    for broken in (text.replace('type="fail">', 'type="fail" >', 1).replace("<failure", "<skipped", 1).replace("</failure>", "</skipped>", 1),
                   text.replace("ssim 0.981 &lt; 0.99", "ssim 0.981 &lt; 0.98", 1),
                   text.replace("&lt;script&gt;", "<script>", 1)):
        with open(os.path.join(out, "broken.xml"), "w") as f:
            f.write(broken)
        try:
            print("twin reported:", must_fail(check_junit, os.path.join(out, "broken.xml"), cases, sd.HOSTILE_SUITE))
        except ET.ParseError as e:
            print("twin reported: not XML:", e)
    # A bad document: exit 2, the place named, the old file kept whole.
    bad = json.load(open(doc))
    bad["cases"][1]["verdict"] = "passed"
    with open(os.path.join(out, "bad.json"), "w") as f:
        json.dump(bad, f)
    r = tool("junit", os.path.join(out, "bad.json"), xml_path, code=2)
    expect(r.stderr.startswith("quatview: error: results: /cases/1/verdict: must be pass, fail, new or error"), r.stderr)
    expect(open(xml_path).read() == text, "a refused document changed the JUnit file")


# ---- the page ----
class Page(html.parser.HTMLParser):
    """What the checks read from index.html: the cases in order, their images, links, scripts and text."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.cases, self.urls, self.scripts, self.external = [], [], 0, []
        self.texts = {}
        self._text_of = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "section" and "case" in a.get("class", "").split():
            self.cases.append({"id": a.get("id"), "verdict": a.get("data-verdict"), "images": []})
        for key in ("src", "href"):
            if key in a:
                self.urls.append(a[key])
        if tag == "img" and self.cases:
            self.cases[-1]["images"].append((a.get("data-image"), a.get("src"), a.get("alt")))
        if tag == "script":
            self.scripts += 1
            if "src" in a:
                self.external.append(a["src"])
        if tag == "link":
            self.external.append(a.get("href"))
        if tag in ("p", "b", "span") and self.cases:
            cls = a.get("class", "")
            if cls in ("message", "value", "threshold"):
                self._text_of = cls
                self.cases[-1].setdefault(cls, "")

    def handle_endtag(self, tag):
        if tag in ("p", "b", "span"):
            self._text_of = None

    def handle_data(self, data):
        if self._text_of and self.cases:
            self.cases[-1][self._text_of] += data


def check_page(folder, cases):
    page = Page()
    page.feed(open(os.path.join(folder, "index.html"), encoding="utf-8").read())
    expect(page.scripts == 1 and not page.external, "scripts %d, external %s (the page must load nothing)" % (page.scripts, page.external))
    for url in page.urls:
        expect(not url.startswith(("/", "http:", "https:", "file:", "//", "data:")) and ".." not in url.split("/"),
               "a link that is not relative inside the report: %r" % url)
        if not url.startswith("#"):
            expect(os.path.isfile(os.path.join(folder, url)), "a link to a missing file: %r" % url)
    rank = {"fail": 0, "error": 1, "new": 2, "pass": 3}
    ordered = sorted(cases, key=lambda c: (rank[c["verdict"]], c["name"]))
    expect([p["id"] for p in page.cases] == ["case-" + c["name"] for c in ordered],
           "case order %s, not %s" % ([p["id"] for p in page.cases], [c["name"] for c in ordered]))
    for p, c in zip(page.cases, ordered):
        expect(p["verdict"] == c["verdict"], "%s: verdict %s" % (c["name"], p["verdict"]))
        if "value" in c:
            expect(float(p.get("value", "nan")) == float("%.6g" % c["value"]), "%s: value %r" % (c["name"], p.get("value")))
            expect(float(p.get("threshold", "nan")) == c["threshold"], "%s: threshold %r" % (c["name"], p.get("threshold")))
        if c["message"]:
            expect(p.get("message") == c["message"].replace("\u0001", "\ufffd"), "%s: message %r" % (c["name"], p.get("message")))
        keys = list(c.get("images", {}))
        shown = sorted({k for k, _, _ in p["images"]})
        expect(shown == sorted(keys), "%s: images %s, not %s" % (c["name"], shown, keys))
        # Both images present: side by side plus slider and flicker, each with expected and actual.
        per_key = {k: sum(1 for x, _, _ in p["images"] if x == k) for k in keys}
        if "expected" in keys and "actual" in keys:
            expect(per_key["expected"] == 3 and per_key["actual"] == 3, "%s: no slider or flicker view (%s)" % (c["name"], per_key))
        for key, src, alt in p["images"]:
            expect(src == c["images"][key], "%s: %s image links %r" % (c["name"], key, src))
    return page


def page(out):
    cases = sd.standard_cases()
    folder = os.path.join(out, "run")
    sd.write_document(folder, cases)
    tool("report", os.path.join(folder, "results.json"), folder)
    check_page(folder, cases)
    text = open(os.path.join(folder, "index.html")).read()
    expect(text.count("<script") == 1 and "<img src=x" not in text, "the hostile message was not escaped")
    # Twins: a missing image, the failure not first, a message unescaped.
    os.rename(os.path.join(folder, "cases/z_fail/diff.png"), os.path.join(out, "diff.png"))
    print("twin reported:", must_fail(check_page, folder, cases))
    os.rename(os.path.join(out, "diff.png"), os.path.join(folder, "cases/z_fail/diff.png"))
    shutil.copy(os.path.join(folder, "index.html"), os.path.join(out, "index.good"))
    for broken in (text.replace('id="case-z_fail"', 'id="case-z_fail_"', 1),
                   text.replace("&lt;script&gt;alert(1)&lt;/script&gt;", "<script>alert(1)</script>", 1)):
        with open(os.path.join(folder, "index.html"), "w") as f:
            f.write(broken)
        print("twin reported:", must_fail(check_page, folder, cases))
    shutil.copy(os.path.join(out, "index.good"), os.path.join(folder, "index.html"))


# ---- merge ----
def shard_cases(k):
    return [sd.case("s%d_pass" % k, "pass", 0.999), sd.case("s%d_fail" % k, "fail", 0.97, message="ssim 0.97 < 0.99")]


def merge(out):
    files = []
    for k in (2, 1, 3):  # out of order: the merge sorts
        files.append(sd.write_document(os.path.join(out, "shard-%d" % k), shard_cases(k), suite="suite.json", shard=(k, 3)))
    merged_json = os.path.join(out, "merged.json")
    tool("merge", merged_json, *files)
    merged = json.load(open(merged_json))
    names = [c["name"] for c in merged["cases"]]
    expect(names == sorted(c["name"] for k in (1, 2, 3) for c in shard_cases(k)), "merged cases %s" % names)
    expect(merged["summary"] == {"cases": 6, "passed": 3, "failed": 3, "new": 0, "errors": 0, "seconds": 1.5},
           "summary %s" % merged["summary"])
    expect(merged["merged"] == files and merged["shard"] == {"index": 1, "total": 1}, "merged %s" % merged["merged"])
    for c in merged["cases"]:
        for key, path in c["images"].items():
            expect(os.path.isabs(path) and os.path.isfile(path), "%s: %s image %s" % (c["name"], key, path))
    # The merged report: one folder holding its images (copied), so it can be uploaded alone.
    report = os.path.join(out, "merged-report")
    tool("report", merged_json, report)
    shutil.rmtree(os.path.join(out, "shard-2"))  # the shards' folders are not needed by the report
    check_page(report, [dict(c, images={k: "cases/%s/%s.png" % (c["name"], k) for k in c["images"]}) for c in merged["cases"]])
    copied = os.path.join(out, "copied.json")
    r = tool("copy", merged_json, report, copied, code=2)  # shard-2's images are gone: named, not skipped
    expect("shard-2/cases/s2_fail/expected.png: cannot open" in r.stderr, r.stderr)
    files[0] = sd.write_document(os.path.join(out, "shard-2"), shard_cases(2), suite="suite.json", shard=(2, 3))
    tool("merge", merged_json, *files)
    tool("junit", merged_json, os.path.join(out, "merged.xml"))
    check_junit(os.path.join(out, "merged.xml"), merged["cases"], "suite.json")
    # What --merge writes: given the shards' folders, exit 1 (cases failed), the report folder with its own
    # results.json (relative paths), JUnit, and --json; a twin merge of passing shards exits 0.
    final, xml_path = os.path.join(out, "final"), os.path.join(out, "final.xml")
    tool("outputs", final, xml_path, os.path.join(out, "final.json"), *[os.path.dirname(f) for f in files], code=1)
    own = json.load(open(os.path.join(final, "results.json")))
    expect(own == json.load(open(os.path.join(out, "final.json"))), "--json differs from the report's results.json")
    expect(own["cases"] == [dict(c, images={k: "cases/%s/%s.png" % (c["name"], k) for k in c["images"]}) for c in merged["cases"]],
           "the report's results.json: %s" % own["cases"][:1])
    check_page(final, own["cases"])
    check_junit(xml_path, merged["cases"], "suite.json")
    passing = [sd.write_document(os.path.join(out, "pass-%d" % k), [sd.case("p%d" % k, "pass", 0.999)], suite="suite.json",
                                 shard=(k, 2)) for k in (1, 2)]
    tool("outputs", "", "", os.path.join(out, "pass.json"), *passing, code=0)
    r = tool("outputs", "", os.path.join(out, "no-such-folder", "x.xml"), "", *passing, code=2)
    expect("no-such-folder/x.xml" in r.stderr, r.stderr)


def refused(out):
    def shard(k, cases, **kw):
        return sd.write_document(os.path.join(out, "r%d" % k), cases, suite=kw.get("suite", "suite.json"), shard=(k, kw.get("total", 2)))

    a = shard(1, [sd.case("same", "pass", 0.999)])
    b = shard(2, [sd.case("other", "pass", 0.999), sd.case("same", "pass", 0.999)])
    r = tool("merge", os.path.join(out, "m.json"), a, b, code=2)
    expect(r.stderr == 'quatview: error: %s: /cases/1/name: case "same" is also in %s (/cases/0)\n' % (b, a), r.stderr)
    r = tool("merge", os.path.join(out, "m.json"), a, code=2)
    expect("/shard: shard 2 of 2 is not among the files merged" in r.stderr, r.stderr)
    c = shard(3, [sd.case("x", "pass", 0.999)], suite="other.json", total=3)
    r = tool("merge", os.path.join(out, "m.json"), a, c, code=2)
    expect(': /suite: "other.json" is another suite than' in r.stderr, r.stderr)
    d = shard(4, [sd.case("y", "pass", 0.999)], total=4)
    r = tool("merge", os.path.join(out, "m.json"), a, d, code=2)
    expect("/shard/total: is 4, " in r.stderr, r.stderr)
    for path, reason in (("../../etc/passwd", 'must not leave the results file\'s folder'),
                         ("/etc/passwd", "must be relative to the results file's folder")):
        doc = json.load(open(a))
        doc["cases"][0]["images"]["actual"] = path
        with open(os.path.join(out, "outside.json"), "w") as f:
            json.dump(doc, f)
        r = tool("merge", os.path.join(out, "m.json"), os.path.join(out, "outside.json"), b, code=2)
        expect("/cases/0/images/actual: " + reason in r.stderr, r.stderr)
    # A sequence case's frames: a frame index out of its frames, a frame image outside the folder.
    seq = shard(1, [sd.sequence_case("seq")])
    for change, where in ((lambda c: c.update(frame=4), "/cases/0/frame: must be a whole number below 4"),
                          (lambda c: c.update(worst_frame=-1), "/cases/0/worst_frame: must be a whole number below 4"),
                          (lambda c: c.update(frame_values=[0.0]), "/cases/0/frame_values: must be an array of a value"),
                          (lambda c: c["frame_images"][1].update(actual="../x.png"),
                           "/cases/0/frame_images/1/actual: must not leave the results file's folder")):
        doc = json.load(open(seq))
        change(doc["cases"][0])
        with open(os.path.join(out, "badframe.json"), "w") as f:
            json.dump(doc, f)
        r = tool("merge", os.path.join(out, "m.json"), os.path.join(out, "badframe.json"), b, code=2)
        expect(where in r.stderr, r.stderr)
    for name in ("", "..", "a/b"):
        doc = json.load(open(a))
        doc["cases"][0]["name"] = name
        with open(os.path.join(out, "badname.json"), "w") as f:
            json.dump(doc, f)
        r = tool("merge", os.path.join(out, "m.json"), os.path.join(out, "badname.json"), b, code=2)
        expect("/cases/0/name: must be a file name" in r.stderr, r.stderr)
    expect(not os.path.exists(os.path.join(out, "m.json")), "a refused merge wrote its output")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tool", help="the quatview binary")
    parser.add_argument("out", help="the folder to write into (the case's folder below it)")
    parser.add_argument("which", choices=["junit", "page", "merge", "refused"])
    args = parser.parse_args()
    TOOL, out, which = args.tool, args.out, args.which
    out = os.path.join(out, which)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    try:
        {"junit": junit, "page": page, "merge": merge, "refused": refused}[which](out)
    except CheckFailed as e:
        print("FAILED:", e)
        sys.exit(1)
    print("ok")
