#!/usr/bin/python3
"""Runs ctest with the arguments given (in the current build directory); if it fails, and
every failed test failed only because LeakSanitizer's own tracer crashed as the process
exited ("Tracer caught signal 11", then "LeakSanitizer has encountered a fatal error",
before any leak report: google/sanitizers#1353, about one process in a few hundred), those
tests run once more. Any other failure stands, and so does a second crash.
"""
import re
import subprocess
import sys

TRACER_CRASH = "LeakSanitizer has encountered a fatal error"


def failed_outputs(log_path):
    """Each failed test's name and output, from ctest's LastTest.log."""
    text = open(log_path, encoding="utf-8", errors="replace").read()
    failed = {}
    for block in re.split(r"\n(?=\d+/\d+ Testing: )", text):
        name = re.match(r"\d+/\d+ Testing: (.*)", block)
        if name and "Test Failed." in block:
            failed[name.group(1).strip()] = block
    return failed


def cmake_escape(name):
    """`name` as a CMake regular expression matching it: its special characters escaped,
    spaces and '#' as they are."""
    return re.sub(r"([.^$*+?()\[\]{}|\\])", r"\\\1", name)


def main():
    args = sys.argv[1:]
    if subprocess.run(["ctest"] + args).returncode == 0:
        return 0
    failed = failed_outputs("Testing/Temporary/LastTest.log")
    if not failed or any(TRACER_CRASH not in output for output in failed.values()):
        return 1
    names = sorted(failed)
    print(f"retry_tracer_crashes: LeakSanitizer's tracer crashed in {', '.join(names)}; "
          "running them once more", flush=True)
    pattern = "|".join("^" + cmake_escape(name) + "$" for name in names)
    return subprocess.run(["ctest", "--output-on-failure", "-R", pattern]).returncode


if __name__ == "__main__":
    sys.exit(main())
