"""The hostile-input corpus: what a case is, and how one is run and checked.

A case is a quatview command run in a fresh sandbox folder (the working directory) holding the case's
files. The run is checked for: the exit code; stderr (one line per error, matching a regex); peak RSS and
wall time within the budgets (time only as a hang detector here) (under an address-space limit, so an allocation past it fails instead of
swapping); that no file of the sandbox was created, changed or removed except those the case names in
`may_change` (so outputs are never lost or half-written, and no temporary is left behind); and, under
strace, that no file named in `forbidden` was ever opened or stat'ed (containment).

Case files live in tests/hostile/cases/*.py, each a module with a list CASES of Case objects.
"""
import dataclasses
import hashlib
import os
import pathlib
import re
import resource
import shutil
import stat
import subprocess
import tempfile
import time
from typing import Callable, Dict, List, Optional, Union

HERE = pathlib.Path(__file__).resolve().parent
DATA = HERE.parent / "data" / "hostile"   # committed files named by their defect
MIB = 1 << 20

# The budgets every case must stay within with quatview's default limits. Peak RSS is asserted (it does
# not depend on how busy the machine is); wall time is a goal measured by bench/hostile_corpus.py on an
# idle machine, and here only a hang detector, HANG_SECONDS, generous enough for a loaded CI runner.
MAX_RSS_MIB = 1024
MAX_SECONDS = 10.0
HANG_SECONDS = 90.0
ADDRESS_SPACE_LIMIT = 4 << 30   # ulimit -v: llvmpipe maps more than it touches


@dataclasses.dataclass
class Case:
    name: str                                  # also the CTest name: hostile.NAME
    args: List[str]                            # quatview's arguments; paths relative to the sandbox
    exit: int                                  # expected exit code
    stderr: Optional[str] = None               # regex searched in stderr (re.S off: '.' stops at newlines)
    # sandbox path -> content; a callable is called when the case runs (large data is not built just to list)
    files: Dict[str, Union[bytes, str, pathlib.Path, Callable[[], Union[bytes, str]]]] = dataclasses.field(
        default_factory=dict)
    setup: Optional[Callable[[pathlib.Path], None]] = None   # makes FIFOs, symlinks, ...
    stdin: Optional[bytes] = None
    may_change: List[str] = dataclasses.field(default_factory=list)  # sandbox paths allowed to change
    forbidden: List[str] = dataclasses.field(default_factory=list)   # sandbox paths never to be touched
    one_line: bool = True                      # stderr is exactly one line (the error)
    stdout: Optional[str] = None               # regex searched in stdout
    not_in_output: List[str] = dataclasses.field(default_factory=list)  # strings never printed
    max_rss_mib: int = MAX_RSS_MIB
    max_seconds: float = MAX_SECONDS       # the goal bench/hostile_corpus.py measures against


def data(name: str) -> pathlib.Path:
    """A committed corpus file, tests/data/hostile/NAME."""
    return DATA / name


def all_cases() -> Dict[str, Case]:
    import importlib.util
    cases: Dict[str, Case] = {}
    for module_path in sorted((HERE / "cases").glob("*.py")):
        spec = importlib.util.spec_from_file_location("hostile_cases_" + module_path.stem, module_path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        for case in module.CASES:
            if case.name in cases:
                raise SystemExit(f"duplicate hostile case {case.name} in {module_path}")
            cases[case.name] = case
    return cases


def snapshot(root: pathlib.Path) -> Dict[str, str]:
    """Every entry under root (symlinks not followed): its kind and, for files, a hash of its bytes."""
    seen: Dict[str, str] = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            full = pathlib.Path(dirpath) / name
            rel = str(full.relative_to(root))
            mode = os.lstat(full).st_mode
            if stat.S_ISLNK(mode):
                seen[rel] = "link:" + os.readlink(full)
            elif stat.S_ISREG(mode):
                seen[rel] = "file:" + hashlib.sha256(full.read_bytes()).hexdigest()
            elif stat.S_ISDIR(mode):
                seen[rel] = "dir"
            else:
                seen[rel] = "special:%o" % stat.S_IFMT(mode)
    return seen


def write_files(root: pathlib.Path, files: Dict[str, Union[bytes, str, pathlib.Path]]) -> None:
    for rel, content in files.items():
        if callable(content):
            content = content()
        target = root / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, pathlib.Path):
            shutil.copyfile(content, target)
        elif isinstance(content, str):
            target.write_text(content)
        else:
            target.write_bytes(content)


def touched_paths(trace: str, sandbox: pathlib.Path) -> List[str]:
    """Paths in strace's output of file system calls, made absolute against the sandbox."""
    paths = []
    # Lines are "PID  call(...)" with -f -o (or "[pid N] call(...)" on a terminal).
    for match in re.finditer(r'^(?:\d+\s+|\[pid\s+\d+\]\s+)?\w+\((?:AT_FDCWD, |-?\d+, )?"((?:[^"\\]|\\.)*)"', trace,
                             re.M):
        p = match.group(1)
        paths.append(os.path.normpath(p if p.startswith("/") else str(sandbox / p)))
    return paths


def run_case(case: Case, quatview: str, sanitized: bool, measured: Optional[dict] = None) -> List[str]:
    """Runs one case; returns the failures (empty when it passed). `measured` receives seconds and RSS."""
    problems: List[str] = []
    with tempfile.TemporaryDirectory(prefix="hostile-") as tmp:
        sandbox = pathlib.Path(tmp).resolve() / "sandbox"
        sandbox.mkdir()
        write_files(sandbox, case.files)
        if case.setup:
            case.setup(sandbox)
        before = snapshot(sandbox)

        trace_file = pathlib.Path(tmp) / "trace"
        use_strace = bool(case.forbidden) and shutil.which("strace") is not None
        command = [quatview] + case.args
        if use_strace:
            command = ["strace", "-f", "-qq", "-o", str(trace_file), "-e",
                       "trace=open,openat,openat2,stat,lstat,newfstatat,statx,readlink,readlinkat,access,"
                       "faccessat,faccessat2,execve,truncate,unlink,unlinkat,rename,renameat,renameat2"] + command

        def limits():
            if not sanitized:  # ASan reserves terabytes of address space
                resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_LIMIT, ADDRESS_SPACE_LIMIT))
            resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

        env = dict(os.environ)
        env.pop("DISPLAY", None)
        env.pop("WAYLAND_DISPLAY", None)
        if use_strace:  # LeakSanitizer cannot run under ptrace; ASan and UBSan still do
            env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":detect_leaks=0"
        env["HOME"] = str(sandbox)  # nothing may be written to the real home (e.g. a Mesa shader cache)
        slack = 4.0 if sanitized else 1.0
        timeout = HANG_SECONDS * slack
        start = time.monotonic()
        try:
            result = subprocess.run(command, cwd=sandbox, input=case.stdin, capture_output=True,
                                    timeout=timeout + 5, preexec_fn=limits, env=env)
        except subprocess.TimeoutExpired:
            return [f"did not finish within {timeout + 5:.0f} s (a hang)"]
        seconds = time.monotonic() - start
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        rss_mib = usage.ru_maxrss / 1024.0
        if measured is not None:
            measured.update(seconds=seconds, rss_mib=rss_mib, exit=result.returncode)
        err = result.stderr.decode("utf-8", "replace")
        out = result.stdout.decode("utf-8", "replace")

        if result.returncode != case.exit:
            problems.append(f"exit {result.returncode}, expected {case.exit}")
        if case.stderr is not None and not re.search(case.stderr, err):
            problems.append(f"stderr does not match {case.stderr!r}")
        if case.one_line and err.count("\n") != 1:
            problems.append(f"stderr has {err.count(chr(10))} lines, expected exactly one")
        for line in err.splitlines():
            if len(line) > 300:
                problems.append(f"a line of stderr is {len(line)} characters long (at most 300)")
        if case.stdout is not None and not re.search(case.stdout, out):
            problems.append(f"stdout does not match {case.stdout!r}")
        for secret in case.not_in_output:
            if secret in err or secret in out:
                problems.append(f"the output contains {secret!r}")
        if not sanitized and rss_mib > case.max_rss_mib:
            problems.append(f"peak RSS {rss_mib:.0f} MiB is over {case.max_rss_mib} MiB")

        after = snapshot(sandbox)
        for rel in sorted(set(before) | set(after)):
            if any(rel == m or rel.startswith(m.rstrip("/") + "/") for m in case.may_change):
                continue
            if before.get(rel) != after.get(rel):
                what = "created" if rel not in before else "removed" if rel not in after else "changed"
                problems.append(f"{rel} was {what}")

        if use_strace:
            touched = set(touched_paths(trace_file.read_text(errors="replace"), sandbox))
            for rel in case.forbidden:
                full = os.path.normpath(str(sandbox / rel))
                if full in touched:
                    problems.append(f"{rel} (outside what the model may name) was opened or examined")

        if problems:
            problems.append(f"command: quatview {' '.join(case.args)}")
            problems.append(f"stderr: {err.strip()[:2000]}")
        if measured is None:
            print(f"hostile.{case.name}: exit {result.returncode}, {seconds:.2f} s, peak RSS {rss_mib:.0f} MiB")
            print(f"stderr: {err.strip()[:2000]}")
    return problems
