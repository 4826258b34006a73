#!/usr/bin/env python3
"""Mutation testing of demefg: plant one bug at a time, rebuild, run the tests, record.

Each mutant of catalogue.txt names a file, an exact code fragment that occurs exactly once
in it and its replacement. The harness copies the source tree to a scratch folder (its own
build directory, reused across mutants and across runs so every rebuild is incremental),
builds and tests the unmutated copy once (a failing baseline makes every verdict
meaningless, so the run stops), then for each mutant in catalogue order grouped by file:
writes the mutated file, rebuilds, runs the README's test command (ctest -LE bench) with a
per-test timeout, records the verdict and restores the file. Verdicts:

  killed        some test failed (the failing tests are recorded)
  timeout       some test ran past its timeout (a hang counts as killed)
  no-build      the mutant does not compile (counts as killed, but says little)
  survived      every test passed
  equivalent    declared equivalent in the catalogue (with its reason); not run

Results accumulate in SCRATCH/results.json (keyed by mutant id, with the git hash and the
fragment they ran on), so `--only` runs add to earlier ones; mutation.md is written from it.
Standard library only.
"""

import argparse
import datetime
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
OPERATORS = ("constant", "sign", "operator", "dropped-term", "swapped-arguments",
             "wrong-branch", "threshold")
REQUIRED = ("file", "operator", "fragment", "replacement")


class CatalogueError(Exception):
    pass


def parse_catalogue(path):
    """Blocks `[id]` followed by `key: value` lines; a value `|` takes the following lines
    indented by four spaces, verbatim (less the indent). `#` starts a comment line."""
    mutants, current, lines = [], None, open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        i += 1
        if not line.strip() or line.startswith("#"):
            continue
        header = re.fullmatch(r"\[([A-Za-z0-9_.-]+)\]\s*", line)
        if header:
            current = {"id": header.group(1), "line": i}
            mutants.append(current)
            continue
        field = re.fullmatch(r"([a-z_]+):\s?(.*)", line)
        if not field or current is None:
            raise CatalogueError(f"{path}:{i}: expected `[id]` or `key: value`, got {line!r}")
        key, value = field.group(1), field.group(2)
        if value == "|":
            block = []
            while i < len(lines) and (lines[i].startswith("    ") or lines[i] == ""):
                block.append(lines[i][4:])
                i += 1
            while block and block[-1] == "":
                block.pop()
            value = "\n".join(block)
        if key in current:
            raise CatalogueError(f"{path}:{i}: {current['id']}: `{key}` given twice")
        current[key] = value
    seen = set()
    for m in mutants:
        where = f"{path}:{m['line']}: {m['id']}"
        if m["id"] in seen:
            raise CatalogueError(f"{where}: duplicate id")
        seen.add(m["id"])
        for key in REQUIRED:
            if key not in m:
                raise CatalogueError(f"{where}: missing `{key}`")
        if m["operator"] not in OPERATORS:
            raise CatalogueError(f"{where}: operator {m['operator']!r} is not one of "
                                 + ", ".join(OPERATORS))
        if m["fragment"] == m["replacement"]:
            raise CatalogueError(f"{where}: the replacement equals the fragment")
    return mutants


def area_of(path):
    parts = path.split("/")
    return "/".join(parts[:2]) if parts[0] == "core" else parts[0]


def check_fragments(mutants, source):
    """Refuse any mutant whose fragment does not occur exactly once in its file."""
    errors = []
    for m in mutants:
        path = os.path.join(source, m["file"])
        if not os.path.isfile(path):
            errors.append(f"{m['id']}: no file {m['file']}")
            continue
        count = open(path, encoding="utf-8").read().count(m["fragment"])
        if count != 1:
            errors.append(f"{m['id']}: the fragment occurs {count} times in {m['file']} "
                          "(it must occur exactly once)")
    if errors:
        raise CatalogueError("\n".join(errors))


def git(source, *args):
    out = subprocess.run(["git", "-C", source, *args], capture_output=True, text=True)
    return out.stdout.strip() if out.returncode == 0 else ""


def source_state(source):
    head = git(source, "rev-parse", "HEAD") or "unknown"
    # The report itself does not make the tree dirty.
    changed = git(source, "status", "--porcelain", "--untracked-files=no").splitlines()
    dirty = any(not line.endswith("mutation.md") for line in changed)
    return head, dirty


def sync_tree(source, target):
    """Copy the tracked files of `source` (as they are in the working tree) to `target`,
    writing only those whose content differs, so the scratch build stays incremental."""
    files = subprocess.run(["git", "-C", source, "ls-files", "-z"], capture_output=True,
                           check=True).stdout.decode().split("\0")
    files = [f for f in files if f and os.path.isfile(os.path.join(source, f))]
    wanted = set(files)
    changed = 0
    for f in files:
        src, dst = os.path.join(source, f), os.path.join(target, f)
        data = open(src, "rb").read()
        if os.path.isfile(dst) and open(dst, "rb").read() == data:
            continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        with open(dst, "wb") as out:
            out.write(data)
        shutil.copymode(src, dst)
        changed += 1
    for root, _, names in os.walk(target):
        for name in names:
            rel = os.path.relpath(os.path.join(root, name), target)
            if rel not in wanted:
                os.remove(os.path.join(root, name))
    return changed


def run(command, cwd=None, timeout=None, log=None):
    start = time.monotonic()
    try:
        out = subprocess.run(command, cwd=cwd, capture_output=True, text=True,
                             timeout=timeout)
        code, text = out.returncode, out.stdout + out.stderr
    except subprocess.TimeoutExpired as e:
        code = None
        text = (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) \
            else (e.stdout or "")
    if log:
        with open(log, "a", encoding="utf-8") as f:
            f.write(f"$ {' '.join(command)}\n{text}\n")
    return code, text, time.monotonic() - start


def niced(command, niceness):
    return ["nice", "-n", str(niceness), *command] if niceness else command


class Scratch:
    def __init__(self, args):
        self.args = args
        self.src = os.path.join(args.scratch, "src")
        self.build = os.path.join(args.scratch, "build")
        self.log = os.path.join(args.scratch, "mutation.log")

    def configure(self):
        if os.path.isfile(os.path.join(self.build, "CMakeCache.txt")):
            return
        code, text, _ = run(niced(["cmake", "-S", self.src, "-B", self.build,
                                   "-DCMAKE_BUILD_TYPE=Release"], self.args.nice),
                            log=self.log)
        if code != 0:
            sys.exit("mutate: configuring the scratch copy failed:\n" + text[-3000:])

    def targets(self):
        """The build targets of --tests (a study test is the program study_test), or all."""
        if not self.args.tests:
            return []
        names = {"study_test" if t.startswith("study.") else t
                 for t in self.args.tests.split(",")}
        return ["--target", *sorted(names)]

    def compile(self, everything=False):
        command = ["cmake", "--build", self.build, "-j", str(self.args.jobs)]
        if not everything:
            command += self.targets()
        code, text, seconds = run(niced(command, self.args.nice), log=self.log)
        return code == 0, text, seconds

    def test(self):
        command = ["ctest", "--test-dir", self.build, "-j", str(self.args.jobs),
                   "--timeout", str(self.args.timeout), *self.args.labels.split()]
        if self.args.tests:
            command += ["-R", "^(" + "|".join(re.escape(t) for t in
                                               self.args.tests.split(",")) + ")$"]
        if self.args.first_kill:
            command.append("--stop-on-failure")
        # The whole run's guard: a hang the per-test timeout misses still ends.
        code, text, seconds = run(niced(command, self.args.nice),
                                  timeout=self.args.run_timeout, log=self.log)
        failed, timed_out = parse_ctest(text)
        if code is None:
            timed_out.append("(the whole test run)")
        return code == 0 and not failed and not timed_out, failed, timed_out, seconds


def parse_ctest(text):
    """The failing and the timed-out tests of a ctest log."""
    failed, timed_out = [], []
    for line in text.splitlines():
        m = re.match(r"\s*\d+/\d+ Test\s+#\d+: (\S+) \.*(.*?)\s+[\d.]+ sec", line)
        if not m or m.group(2).strip() == "Passed":
            continue
        (timed_out if "Timeout" in m.group(2) else failed).append(m.group(1))
    return failed, timed_out


def fingerprint(m):
    text = m["file"] + "\0" + m["fragment"] + "\0" + m["replacement"]
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def load_results(path):
    return json.load(open(path, encoding="utf-8")) if os.path.isfile(path) else {}


def save_results(path, results):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(results, f, indent=1, sort_keys=True)
    os.replace(tmp, path)


def run_mutants(args, mutants, scratch, results, results_path, head):
    by_file = {}
    for m in mutants:
        by_file.setdefault(m["file"], []).append(m)
    todo = [m for group in by_file.values() for m in group if "equivalent" not in m]
    for n, m in enumerate(todo, 1):
        path = os.path.join(scratch.src, m["file"])
        original = open(path, encoding="utf-8").read()
        print(f"[{n}/{len(todo)}] {m['id']} ({m['file']}, {m['operator']}) ...", end=" ",
              flush=True)
        start = time.monotonic()
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(m["fragment"], m["replacement"], 1))
            built, _, build_seconds = scratch.compile()
            failed, timed_out, test_seconds = [], [], 0.0
            if not built:
                verdict = "no-build"
            else:
                passed, failed, timed_out, test_seconds = scratch.test()
                verdict = "survived" if passed else ("timeout" if timed_out and not failed
                                                     else "killed")
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        key = m["id"] + (" @ " + args.tests if args.tests else "")
        results[key] = {
            "verdict": verdict, "failed": failed, "timed_out": timed_out,
            "build_seconds": round(build_seconds, 1), "test_seconds": round(test_seconds, 1),
            "git": head, "fingerprint": fingerprint(m), "first_kill": args.first_kill,
            "scope": args.tests or "",
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
        }
        save_results(results_path, results)
        killers = ", ".join(failed + timed_out)
        print(f"{verdict}{' by ' + killers if killers else ''} "
              f"({time.monotonic() - start:.0f} s)", flush=True)
    # Leave the scratch build matching the restored tree for the next run.
    scratch.compile(everything=not args.tests)


def write_report(args, mutants, results, head, dirty, path):
    rows, counts, current = [], {}, 0
    survivors = []
    def result_of(m):
        """The full run's result of a mutant, else a targeted one."""
        r = results.get(m["id"])
        if r is None:
            r = next((v for k, v in sorted(results.items()) if k.startswith(m["id"] + " @ ")),
                     None)
        return r

    for m in mutants:
        r = result_of(m)
        if "equivalent" in m:
            verdict, killers = "equivalent", ""
        elif r is None or r["fingerprint"] != fingerprint(m):
            verdict, killers = "not run", ""
        else:
            verdict = r["verdict"]
            killers = ", ".join(r["failed"] + [t + " (timeout)" for t in r["timed_out"]])
            if r.get("scope"):
                verdict += " (targeted)"
                killers = (killers or "–") + f"; only {r['scope'].replace(',', ', ')} run"
            else:
                current += r["git"] == head
                also = sorted(k for k in results if k.startswith(m["id"] + " @ ")
                              and results[k]["fingerprint"] == fingerprint(m)
                              and results[k]["verdict"] != "survived")
                if also:
                    killers += "; also " + ", ".join(
                        ", ".join(results[k]["failed"]) + " (targeted)" for k in also)
        counts[verdict] = counts.get(verdict, 0) + 1
        if verdict.startswith("survived"):
            survivors.append(m)
        rows.append(f"| {m['id']} | `{m['file']}` | {m['operator']} | {verdict} | "
                    f"{killers or '–'} |")
    targeted = sum(v for k, v in counts.items() if k.endswith("(targeted)"))
    ran = sum(counts.get(v, 0) for v in ("killed", "timeout", "no-build", "survived"))
    killed = ran - counts.get("survived", 0)
    hashes = sorted({results[m["id"]]["git"] for m in mutants if m["id"] in results
                     and "equivalent" not in m})
    seconds = sum(r["build_seconds"] + r["test_seconds"] for r in results.values())
    by_kind, by_area = {}, {}
    for m in mutants:
        by_kind[m["operator"]] = by_kind.get(m["operator"], 0) + 1
        by_area[area_of(m["file"])] = by_area.get(area_of(m["file"]), 0) + 1
    out = ["# Mutation testing", "",
           "Generated by `verification/mutation/mutate.py` from "
           "`verification/mutation/catalogue.txt`; not edited by hand.", "",
           f"- source: git `{head}`{' (with uncommitted changes)' if dirty else ''}; "
           f"results from {', '.join('`' + h[:12] + '`' for h in hashes) or 'no run'} "
           f"({current} of {ran} run on this hash)",
           f"- test command per mutant: `ctest -LE bench` "
           f"(`{args.labels}`, per-test timeout {args.timeout} s)",
           f"- mutants: {len(mutants)} ({', '.join(f'{k} {v}' for k, v in sorted(by_kind.items()))})",
           f"- by area: {', '.join(f'{k} {v}' for k, v in sorted(by_area.items()))}",
           f"- run: {ran}; killed {counts.get('killed', 0)}, timeout "
           f"{counts.get('timeout', 0)}, no-build {counts.get('no-build', 0)}, survived "
           f"{counts.get('survived', 0)}; equivalent {counts.get('equivalent', 0)}; "
           f"not run {counts.get('not run', 0)}; targeted {targeted} (only the named tests "
           "built and run: a check of a test written for a mutant, not in the kill ratio)",
           f"- kill ratio: {killed}/{ran} = {100.0 * killed / ran:.1f} % of the non-equivalent "
           "mutants run" if ran else "- kill ratio: no mutant run",
           f"- time: {seconds / 60:.1f} min of rebuilds and test runs", "",
           "Killing tests are all the failing tests, or the first ones when the run stopped at "
           "the first failure (`--first-kill`).", "",
           "| id | file | operator | result | killed by |", "|---|---|---|---|---|", *rows, ""]
    if args.without:
        new_tests = set(args.without.split(","))
        before, unknown = [], 0
        for m in mutants:
            r = results.get(m["id"])
            if "equivalent" in m or r is None or r["fingerprint"] != fingerprint(m):
                continue
            killers = set(r["failed"] + r["timed_out"])
            if r["verdict"] == "survived" or (r["verdict"] in ("killed", "timeout")
                                              and killers <= new_tests):
                if r["first_kill"] and r["verdict"] != "survived":
                    unknown += 1
                else:
                    before.append(m["id"])
        out += ["## Before the tests added for the survivors", "",
                f"Without {', '.join('`' + t + '`' for t in sorted(new_tests))}, "
                f"{len(before)} of the {ran} mutants run survive (their only killing tests are "
                f"those): {', '.join(before) or 'none'}"
                + (f"; {unknown} killed only by them in runs stopped at the first failure are "
                   "not counted" if unknown else "") + ".", ""]
    out += ["## Survivors", ""]
    if not survivors:
        out += ["None.", ""]
    for m in survivors:
        out += [f"### {m['id']} (`{m['file']}`, {m['operator']})", "",
                m.get("note", "").strip() or "(no note)", "",
                f"Would be caught by: {m.get('caught_by', 'a test still to be written')}", ""]
    out += ["## Equivalent mutants", ""]
    equivalents = [m for m in mutants if "equivalent" in m]
    out += [f"- **{m['id']}** (`{m['file']}`): {m['equivalent']}" for m in equivalents] or \
        ["None."]
    out.append("")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write("\n".join(out))
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--source", default=os.path.normpath(os.path.join(HERE, "..", "..")),
                   help="the demefg tree to mutate (default: this one)")
    p.add_argument("--catalogue", default=os.path.join(HERE, "catalogue.txt"))
    p.add_argument("--scratch", default="/tmp/demefg-mutation",
                   help="scratch copy and its build directory (reused across runs)")
    p.add_argument("--out", default=os.path.join(HERE, "mutation.md"))
    p.add_argument("--only", help="comma-separated mutant ids")
    p.add_argument("--list", action="store_true", help="list the catalogue and exit")
    p.add_argument("--report-only", action="store_true",
                   help="write mutation.md from the stored results, run nothing")
    p.add_argument("--skip-baseline", action="store_true",
                   help="do not build and test the unmutated copy first")
    p.add_argument("--first-kill", action="store_true",
                   help="stop a mutant's test run at its first failing test (faster)")
    p.add_argument("--labels", default="-LE bench", help="ctest label selection")
    p.add_argument("--without", default="dem_two_body,dem_no_tension_clip,geometry_sliver,efg_conditioning_svd",
                   help="comma-separated tests added for earlier survivors: the report counts "
                        "the mutants only they kill")
    p.add_argument("--timeout", type=int, default=600, help="per-test timeout [s]")
    p.add_argument("--run-timeout", type=int, default=1800,
                   help="timeout of one mutant's whole test run [s]")
    p.add_argument("--tests", help="comma-separated test names: build and run only these "
                                  "(a targeted check; the verdicts are marked as such)")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--nice", type=int, default=10)
    args = p.parse_args()

    try:
        mutants = parse_catalogue(args.catalogue)
        check_fragments(mutants, args.source)
    except CatalogueError as e:
        sys.exit(f"mutate: {e}")
    if args.only:
        wanted = args.only.split(",")
        unknown = set(wanted) - {m["id"] for m in mutants}
        if unknown:
            sys.exit("mutate: unknown mutant ids: " + ", ".join(sorted(unknown)))
    if args.list:
        for m in mutants:
            tag = " [equivalent]" if "equivalent" in m else ""
            print(f"{m['id']:28} {m['operator']:18} {m['file']}{tag}")
        return
    head, dirty = source_state(args.source)
    results_path = os.path.join(args.scratch, "results.json")
    results = load_results(results_path)
    if not args.report_only:
        os.makedirs(args.scratch, exist_ok=True)
        scratch = Scratch(args)
        changed = sync_tree(args.source, scratch.src)
        print(f"scratch copy {scratch.src}: {changed} files updated", flush=True)
        check_fragments(mutants, scratch.src)
        scratch.configure()
        if not args.skip_baseline:
            print("baseline: build and test the unmutated copy ...", end=" ", flush=True)
            built, text, build_seconds = scratch.compile()
            if not built:
                sys.exit("\nmutate: the unmutated copy does not build:\n" + text[-3000:])
            passed, failed, timed_out, test_seconds = scratch.test()
            if not passed:
                sys.exit("\nmutate: the unmutated copy fails its tests: "
                         + ", ".join(failed + timed_out))
            print(f"passes ({build_seconds:.0f} s build, {test_seconds:.0f} s tests)")
        selected = [m for m in mutants if not args.only or m["id"] in args.only.split(",")]
        start = time.monotonic()
        run_mutants(args, selected, scratch, results, results_path, head)
        print(f"{len(selected)} mutants in {(time.monotonic() - start) / 60:.1f} min")
    write_report(args, mutants, results, head, dirty, args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
