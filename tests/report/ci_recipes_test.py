"""docs/CI.md's recipes run as written (issue 22, item 5): python3 ci_recipes_test.py QUATVIEW MODELS OUT
github|gitlab [--install]. The recipe between `<!-- ci-recipe NAME -->` and `<!-- /ci-recipe -->` is read
as YAML, and its jobs are played as the CI would: GitHub's matrix (one fresh workspace per shard,
`${{ matrix.shard }}` and `${{ strategy.job-total }}` filled in, `if: always()` after a failure, the
checkout, upload-artifact, download-artifact and junit-report actions done by copying and parsing), or
GitLab's stages (`parallel: N` copies with CI_NODE_INDEX/CI_NODE_TOTAL, `when: always`, every earlier
job's artifacts extracted into the next stage's workspace, artifacts:reports:junit parsed). Every `run:`
and `script:` line runs literally in bash -e, with QUATVIEW's folder first on PATH; the install commands
(the step "Install quatview", GitLab's before_script) run only with --install (scripts/package-test, as
root with the .deb). The repository: a suite of generated models and baselines from `--update all`.
Checks: every case runs in exactly one shard, each shard and the merge pass, the merged report and JUnit
hold every case once. Twin: one baseline replaced by another case's picture: exactly the shard that has
the case fails, the merge still runs and exits 1, its JUnit has one failure naming that case."""
import argparse
import fnmatch
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class CheckFailed(Exception):
    pass


def expect(condition, what):
    if not condition:
        raise CheckFailed(what)


def recipe(name):
    text = open(os.path.join(ROOT, "docs", "CI.md"), encoding="utf-8").read()
    m = re.search(r"^<!-- ci-recipe %s -->\n```yaml\n(.*?)^```\n<!-- /ci-recipe -->$" % name, text, re.S | re.M)
    expect(m, "docs/CI.md has no recipe %r between markers" % name)
    return yaml.safe_load(m.group(1))


def make_repository(quatview, models, repo, install):
    """A user's repository: models, suite.json, its baselines (made and committed before the pipeline)."""
    os.makedirs(os.path.join(repo, "models"))
    for f in ("letter_f.glb", "hierarchy_textured.gltf", "hierarchy_textured.bin", "checker.png"):
        shutil.copy(os.path.join(models, f), os.path.join(repo, "models", f))
    shutil.copy(os.path.join(ROOT, "assets", "quatview_axes.gltf"), os.path.join(repo, "models"))
    cases = [{"name": "axes_%d" % a, "model": "models/quatview_axes.gltf", "axis-angle": "0,1,0,%d" % a} for a in (0, 30, 60, 90)]
    cases += [{"name": "letter_%s" % n, "model": "models/letter_f.glb", "axis-angle": aa, "metric": "ssim"}
              for n, aa in (("front", "0,1,0,0"), ("turned", "1,1,0,40"))]
    cases += [{"name": "hierarchy", "model": "models/hierarchy_textured.gltf", "axis-angle": "0,1,0,-35", "metric": "flip"}]
    with open(os.path.join(repo, "suite.json"), "w") as f:
        json.dump({"defaults": {"size": "64x64"}, "cases": cases}, f, indent=1)
    r = subprocess.run([quatview, "test", "suite.json", "--update", "all", "--quiet"], cwd=repo, capture_output=True, text=True)
    expect(r.returncode == 0, "making the baselines: exit %d\n%s" % (r.returncode, r.stderr))
    if install:
        for deb in glob.glob(install):
            shutil.copy(deb, repo)
    return [c["name"] for c in cases]


class Run:
    """One pipeline played: what each command exited with, the artifacts, the JUnit files reported."""

    def __init__(self, repo, work, env, install):
        self.repo, self.work, self.env, self.install = repo, work, env, install
        self.exits = []  # (job, command, exit code)
        self.junit = []  # JUnit files a reporter read: (job, path)
        self._n = 0

    def workspace(self):
        self._n += 1
        ws = os.path.join(self.work, "ws%d" % self._n)
        os.makedirs(ws)
        return ws

    def shell(self, job, script, ws, env):
        r = subprocess.run(["bash", "-e", "-c", script], cwd=ws, env=env, capture_output=True, text=True, timeout=120)
        self.exits.append((job, script, r.returncode))
        if r.returncode not in (0, 1):
            raise CheckFailed("%s: %r exited %d\n%s%s" % (job, script, r.returncode, r.stdout, r.stderr))
        return r.returncode == 0


def junit_cases(path):
    root = ET.parse(path).getroot()
    suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
    return [(t.get("name"), [e.tag for e in t]) for s in suites for t in s.findall("testcase")]


# ---- GitHub Actions ----
def play_github(workflow, run):
    expect(set(workflow) >= {"jobs"}, "no jobs")
    artifacts = os.path.join(run.work, "artifacts")
    os.makedirs(artifacts)
    passed = {}
    for name, job in workflow["jobs"].items():  # in file order; each job's needs come before it
        needs = job.get("needs", [])
        needs = [needs] if isinstance(needs, str) else needs
        expect(all(n in passed for n in needs), "%s needs a later job" % name)
        if not all(passed[n] for n in needs) and "always()" not in str(job.get("if", "")):
            passed[name] = False
            continue
        shards = job.get("strategy", {}).get("matrix", {}).get("shard")
        combos = [{"matrix.shard": str(s)} for s in shards] if shards else [{}]
        ok = True
        for index, combo in enumerate(combos):
            context = dict(combo, **{"strategy.job-total": str(len(combos)), "strategy.job-index": str(index)})

            def fill(text):
                def one(m):
                    expect(m.group(1) in context, "%s: an expression the test does not know: %s" % (name, m.group(0)))
                    return context[m.group(1)]
                return re.sub(r"\$\{\{\s*([\w.-]+)\s*\}\}", one, str(text))

            ws, success = run.workspace(), True
            for step in job["steps"]:
                if not success and "always()" not in str(step.get("if", "")):
                    continue
                params = {k: fill(v) for k, v in step.get("with", {}).items()}
                if "run" in step:
                    if step.get("name") == "Install quatview" and not run.install:
                        continue
                    success = run.shell(name, fill(step["run"]), ws, run.env) and success
                elif step["uses"].startswith("actions/checkout@"):
                    shutil.copytree(run.repo, ws, dirs_exist_ok=True)
                elif step["uses"].startswith("actions/upload-artifact@"):
                    source = os.path.join(ws, params["path"])
                    expect(os.path.isdir(source), "%s: upload-artifact: no %s" % (name, params["path"]))
                    shutil.copytree(source, os.path.join(artifacts, params["name"]))
                elif step["uses"].startswith("actions/download-artifact@"):
                    for a in sorted(os.listdir(artifacts)):
                        if fnmatch.fnmatch(a, params["pattern"]):
                            shutil.copytree(os.path.join(artifacts, a), os.path.join(ws, params["path"], a))
                elif step["uses"].startswith(("mikepenz/action-junit-report@", "dorny/test-reporter@")):
                    paths = glob.glob(os.path.join(ws, params.get("report_paths", params.get("path", ""))))
                    expect(paths, "%s: the JUnit reporter finds no file" % name)
                    run.junit += [(name, p) for p in paths]
                else:
                    raise CheckFailed("%s: an action the test does not play: %s" % (name, step["uses"]))
            ok = ok and success
        passed[name] = ok
    return artifacts


# ---- GitLab CI ----
def play_gitlab(config, run):
    store = os.path.join(run.work, "artifacts")  # every finished job's artifacts, at their paths
    os.makedirs(store)
    failed = False
    for stage in config["stages"]:
        stage_failed = False
        for name, job in config.items():
            if not isinstance(job, dict) or job.get("stage") != stage:
                continue
            if failed and job.get("when", "on_success") != "always":
                continue
            total = job.get("parallel")
            for k in range(1, (total or 1) + 1):
                env = dict(run.env)
                if total:
                    env.update(CI_NODE_INDEX=str(k), CI_NODE_TOTAL=str(total))
                ws = run.workspace()
                shutil.copytree(run.repo, ws, dirs_exist_ok=True)
                shutil.copytree(store, ws, dirs_exist_ok=True)
                lines = (job.get("before_script", []) if run.install else []) + job["script"]
                success = run.shell(name, "\n".join(lines), ws, env)
                stage_failed = stage_failed or not success
                artifacts = job.get("artifacts", {})
                if success or artifacts.get("when") == "always":
                    expand = lambda p: re.sub(r"\$(\w+)", lambda m: env.get(m.group(1), ""), p)  # noqa: E731
                    for p in artifacts.get("paths", []):
                        p = expand(p).rstrip("/")
                        source = os.path.join(ws, p)
                        expect(os.path.exists(source), "%s: artifacts:paths: no %s" % (name, p))
                        (shutil.copytree if os.path.isdir(source) else shutil.copy)(source, os.path.join(store, p))
                    report = artifacts.get("reports", {}).get("junit")
                    if report:
                        path = os.path.join(ws, expand(report))
                        expect(os.path.isfile(path), "%s: artifacts:reports:junit: no %s" % (name, report))
                        run.junit.append((name, path))
        failed = failed or stage_failed
    return store


def check(run, names, merged_report, broken=None):
    """Every case in exactly one shard, the shards' and merge's exits, the merged report and JUnit."""
    renders = [(job, code) for job, script, code in run.exits if "suite.json" in script and "--merge" not in script]
    merges = [(job, code) for job, script, code in run.exits if "--merge" in script]
    expect(len(renders) >= 2 and len(merges) == 1, "commands run: %s" % [(j, s[:60], c) for j, s, c in run.exits])
    want_failing = 1 if broken else 0
    expect(sum(code == 1 for _, code in renders) == want_failing, "shard exits %s" % renders)
    expect(merges[0][1] == want_failing, "the merge exited %d" % merges[0][1])
    results = json.load(open(os.path.join(merged_report, "results.json")))
    got = [c["name"] for c in results["cases"]]
    expect(got == sorted(names), "the merged report's cases %s, not %s" % (got, sorted(names)))
    expect(len(results["merged"]) == len(renders), "merged %s from %d shards" % (results["merged"], len(renders)))
    failing = sorted(c["name"] for c in results["cases"] if c["verdict"] != "pass")
    expect(failing == ([broken] if broken else []), "failing cases %s" % failing)
    for c in results["cases"]:
        for key, path in c.get("images", {}).items():
            expect(os.path.isfile(os.path.join(merged_report, path)), "%s: no %s image in the merged report" % (c["name"], key))
    index = open(os.path.join(merged_report, "index.html")).read()
    if broken:
        first = index.index('<section class="case"')
        expect(index[first:first + 200].find('id="case-%s"' % broken) > 0, "the failed case is not first in the page")
    reported = {}
    for job, path in run.junit:
        for case, children in junit_cases(path):
            reported.setdefault(case, []).append(children)
    for name in names:
        expect(name in reported, "no JUnit testcase for %s" % name)
    bad = sorted(n for n, runs in reported.items() if any("failure" in ch or "error" in ch for ch in runs))
    expect(bad == ([broken] if broken else []), "JUnit failures %s" % bad)


def main(quatview, models, out, which, install):
    out = os.path.join(out, "ci_" + which)
    shutil.rmtree(out, ignore_errors=True)
    repo = os.path.join(out, "repo")
    quatview = os.path.abspath(quatview)
    names = make_repository(quatview, models, repo, install)
    env = dict(os.environ, PATH=os.path.dirname(os.path.abspath(quatview)) + os.pathsep + os.environ["PATH"])
    for k in ("CI_NODE_INDEX", "CI_NODE_TOTAL"):
        env.pop(k, None)
    config = recipe(which)
    for broken in (None, "letter_turned"):
        if broken:  # the twin: a baseline that is another case's picture
            shutil.copy(os.path.join(repo, "suite.baselines", "letter_front.png"),
                        os.path.join(repo, "suite.baselines", broken + ".png"))
        run = Run(repo, os.path.join(out, "twin" if broken else "run"), env, install)
        os.makedirs(run.work)
        if which == "github":
            artifacts = play_github(config, run)
            merged = os.path.join(artifacts, "snapshot-report")
        else:
            artifacts = play_gitlab(config, run)
            merged = os.path.join(artifacts, "report")
        check(run, names, merged, broken)
        print("%s: %d commands, %s" % ("twin" if broken else "run", len(run.exits),
                                        [(j, c) for j, _, c in run.exits]))
    return 0


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("models", help="the folder of generated test models")
    parser.add_argument("out", help="the folder to write into")
    parser.add_argument("which", choices=["github", "gitlab"], help="the CI whose recipe is played")
    parser.add_argument("--install", help="the .deb (a glob) the recipe's install commands install")
    args = parser.parse_args()
    try:
        sys.exit(main(args.quatview, args.models, args.out, args.which, args.install))
    except CheckFailed as e:
        print("FAILED:", e)
        sys.exit(1)
