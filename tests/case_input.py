"""The input of a command-line test (restart_check.py, ranks_check.py): read, edited by
--replace OLD NEW pairs (each OLD must occur), in a fresh work directory."""
import os
import shutil
import sys


def prepare(work, path, replace):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    text = open(path).read()
    for old, new in replace:
        if old not in text:
            sys.exit(f'FAIL: --replace: {old!r} is not in {path}')
        text = text.replace(old, new, 1)
    return text
