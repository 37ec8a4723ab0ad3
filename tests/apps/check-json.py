#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# check-json.py SCHEMA -- COMMAND ARGS...: runs an app with --json, and checks that it exits 0,
# that its output is JSON valid under SCHEMA (docs/schemas/), and that the schema is strict
# enough to catch a renamed, a missing and a retyped field (so this test can fail).
import copy
import json
import subprocess
import sys

import jsonschema


def first_scalar_path(doc, path=()):
    """The path to the first number, string or boolean field of nested objects."""
    if isinstance(doc, dict):
        for key, value in doc.items():
            if isinstance(value, (bool, int, float, str)):
                return path + (key,)
        for key, value in doc.items():
            found = first_scalar_path(value, path + (key,))
            if found:
                return found
    return None


def main():
    schema_path = sys.argv[1]
    command = sys.argv[sys.argv.index("--") + 1:]
    with open(schema_path) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"FAIL: exit status {run.returncode}\n{run.stderr}")
    doc = json.loads(run.stdout)
    errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.path))
    if errors:
        for e in errors:
            print(f"FAIL: {'/'.join(map(str, e.path))}: {e.message}")
        sys.exit(1)
    # The schema must reject the document with a field renamed, removed or retyped.
    top = next(iter(doc))
    renamed = copy.deepcopy(doc)
    renamed[top + "_renamed"] = renamed.pop(top)
    removed = copy.deepcopy(doc)
    del removed[top]
    retyped = copy.deepcopy(doc)
    where = first_scalar_path(retyped)
    target = retyped
    for key in where[:-1]:
        target = target[key]
    value = target[where[-1]]
    target[where[-1]] = [value] if not isinstance(value, list) else "text"
    for name, bad in (("renamed " + top, renamed), ("removed " + top, removed), ("retyped " + "/".join(where), retyped)):
        if validator.is_valid(bad):
            sys.exit(f"FAIL: the schema accepts the output with {name}")
    print(f"ok: {schema_path.split('/')[-1]} holds for {' '.join(command[:2])}")


main()
