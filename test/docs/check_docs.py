#!/usr/bin/env python3
"""Checks the repository's Markdown files.

Usage: check_docs.py REPO_ROOT
       check_docs.py --self-test   (runs the checks on a made-up tree with one fault of each
                                    kind and fails unless every one is reported)

Every Markdown file tracked under REPO_ROOT (build trees and .git skipped) must have:
  - relative links [text](target) whose target exists, and whose #anchor, if any, names a
    heading of the target file (GitHub's slug rules);
  - every repository path it names (doc/..., include/..., bench/..., src/..., test/...,
    scripts/..., and the top-level files) existing, globs such as src/ros/conversions.*
    matching at least one file;
  - no first person (I, we, our, us) and no work-session wording or dates outside code blocks.
Prints one line per problem, FILE:LINE: message, and exits 1 if there is any.
"""
import glob
import os
import re
import sys

TOP_DIRS = ("doc", "bench", "include", "src", "test", "scripts", "config", "launch", "msg", "srv",
            "urdf", "rviz", "cmake", ".ci")
TOP_FILES = ("README.md", "CHANGELOG.md", "CMakeLists.txt", "package.xml", "Doxyfile")
SKIP_DIRS = re.compile(r"^(build[^/]*|install|log|\.git|plots)(/|$)")

LINK = re.compile(r"(?<!\!)\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)|!\[[^\]]*\]\(([^)\s]+)\)")
PATH = re.compile(r"(?<![\w./<>$~-])((?:" + "|".join(re.escape(d) for d in TOP_DIRS) +
                  r")/[A-Za-z0-9_.*+/-]*)")
TOP_FILE = re.compile(r"(?<![\w./-])(" + "|".join(re.escape(f) for f in TOP_FILES) + r")(?![\w.-])")
WORDING = [
    (re.compile(r"\b(I|[Ww]e|[Oo]ur|[Oo]urselves)\b"), "first person"),
    (re.compile(r"(?<![\d.] )(?<![\d.])\b[Uu]s\b"), "first person ('us'; microseconds are written after a number)"),
    (re.compile(r"\b[Ss]essions?\b"), "work-session wording"),
    (re.compile(r"\bfor the lead\b|\bthe lead\b", re.I), "a reader who is not a user"),
    (re.compile(r"\b20\d\d-[01]\d-[0-3]\d\b"), "a date (history belongs in git log or CHANGELOG.md)"),
]


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    s = heading.strip().lower()
    s = re.sub(r"`", "", s)
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def headings(path, cache={}):
    if path not in cache:
        anchors, seen = set(), {}
        in_code = False
        for line in open(path, encoding="utf-8"):
            if line.lstrip().startswith("```"):
                in_code = not in_code
                continue
            m = None if in_code else re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                base = slug(m.group(1))
                n = seen.get(base, 0)
                anchors.add(base if n == 0 else "%s-%d" % (base, n))
                seen[base] = n + 1
        cache[path] = anchors
    return cache[path]


def markdown_files(root):
    out = []
    for dirpath, dirnames, filenames in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        rel = "" if rel == "." else rel
        dirnames[:] = [d for d in dirnames if not SKIP_DIRS.match(os.path.join(rel, d) if rel else d)]
        for f in filenames:
            if f.endswith(".md"):
                out.append(os.path.join(rel, f) if rel else f)
    return sorted(out)


def path_exists(root, p):
    p = p.rstrip(".,:;")
    if not p or p.endswith("/..."):
        return True
    full = os.path.join(root, p)
    if any(c in p for c in "*?["):
        return bool(glob.glob(full))
    return os.path.exists(full)


def check_file(root, rel):
    problems = []
    path = os.path.join(root, rel)
    here = os.path.dirname(path)
    in_code = False
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        fence = line.lstrip().startswith("```")
        if fence:
            in_code = not in_code
        # Links (outside code blocks).
        if not in_code and not fence:
            for m in LINK.finditer(line):
                target = m.group(1) or m.group(2)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                    continue
                file_part, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(here, file_part)) if file_part else path
                if not os.path.exists(dest):
                    problems.append("%s:%d: link to a missing file: %s" % (rel, n, target))
                elif anchor and dest.endswith(".md") and anchor not in headings(dest):
                    problems.append("%s:%d: link to a missing heading: %s" % (rel, n, target))
        # Repository paths, also in code blocks (commands name real files).
        for m in PATH.finditer(line):
            p = m.group(1)
            if not path_exists(root, p):
                problems.append("%s:%d: names a path that does not exist: %s" % (rel, n, p))
        for m in TOP_FILE.finditer(line):
            if not os.path.exists(os.path.join(root, m.group(1))):
                problems.append("%s:%d: names a file that does not exist: %s" % (rel, n, m.group(1)))
        # Wording (prose only: code blocks and inline code are left alone).
        if not in_code and not fence:
            prose = re.sub(r"`[^`]*`", "", line)
            for rx, what in WORDING:
                m = rx.search(prose)
                if m:
                    problems.append("%s:%d: %s: '%s'" % (rel, n, what, m.group(0)))
    return problems


def self_test():
    import tempfile
    faults = {
        "missing link": "[x](nope.md)",
        "missing anchor": "[x](a.md#no-such-heading)",
        "missing path": "see `doc/none.md`",
        "missing glob": "see src/none.*",
        "first person": "Here we plan.",
        "us": "It tells us.",
        "session": "Added this session.",
        "lead": "A note for the lead.",
        "date": "Run on 2026-12-17.",
    }
    clean = ("# Title\n\n## A heading, with `code`\n\n[ok](#a-heading-with-code) [ok](a.md#title) "
             "`doc/a.md` src/x.* took 23 us and 0.5 us\n\n```\nwe I us 2026-12-17 in code\n```\n")
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "doc"))
        os.makedirs(os.path.join(root, "src"))
        open(os.path.join(root, "src", "x.cpp"), "w").close()
        open(os.path.join(root, "doc", "a.md"), "w").write(clean)
        if check_file(root, "doc/a.md"):
            print("self-test: the clean file was reported:", check_file(root, "doc/a.md"))
            return 1
        missed = []
        for name, text in faults.items():
            open(os.path.join(root, "doc", "b.md"), "w").write("# B\n\n" + text + "\n")
            if not check_file(root, "doc/b.md"):
                missed.append(name)
        if missed:
            print("self-test: not reported:", ", ".join(missed))
            return 1
    print("docs check self-test: %d faults reported, the clean file passes" % len(faults))
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    root = os.path.abspath(sys.argv[1])
    files = markdown_files(root)
    problems = []
    for rel in files:
        problems += check_file(root, rel)
    for p in problems:
        print(p)
    print("docs check: %d Markdown files, %d problems" % (len(files), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
