#!/usr/bin/env python3
"""Every report.json the other tests made, against docs/schemas/report.schema.json.

The tests keep a copy of each report.json they leave, with the manifest beside it, in one folder
(tests/support/report_collector.cpp, tests/cli/lib.sh; ctest runs this after them). A report is
checked when its manifest lists it with its bytes and XXH3-128 hash, as rubicon writes it: that is
a report rubicon wrote, not one a test wrote or changed on purpose (those are counted apart).

Usage: test_outputs_test.py --root SOURCE_ROOT --kept FOLDER
Exit 0 when every report rubicon wrote matches the schema, 1 with each failure on its own line.
"""

import argparse
import collections
import json
import pathlib
import sys

import jsonschema
import xxhash


def written_by_rubicon(report):
    """Whether the manifest beside `report` lists it as it is."""
    try:
        manifest = json.loads((report.parent / "rubicon-manifest.json").read_text(encoding="utf-8"))
        listed = {f["name"]: f for f in manifest["files"]}.get(report.name)
        data = report.read_bytes()
    except (OSError, ValueError, KeyError, TypeError):
        return False
    return listed is not None and listed.get("bytes") == len(data) and listed.get("xxh3_128") == xxhash.xxh3_128_hexdigest(data)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", required=True, type=pathlib.Path)
    parser.add_argument("--kept", required=True, type=pathlib.Path)
    arguments = parser.parse_args()
    schema = json.loads((arguments.root / "docs" / "schemas" / "report.schema.json").read_text(encoding="utf-8"))
    validator = jsonschema.Draft202012Validator(schema)
    failures = []
    checked = collections.Counter()
    changed = 0
    for report in sorted(arguments.kept.glob("**/report.json")):
        if not written_by_rubicon(report):
            changed += 1
            continue
        test = report.relative_to(arguments.kept).parts[0]
        checked[test] += 1
        errors = sorted(validator.iter_errors(json.loads(report.read_text(encoding="utf-8"))), key=lambda e: list(e.absolute_path))
        if errors:
            where = "/".join(str(p) for p in errors[0].absolute_path) or "the document"
            failures.append(f"{report.relative_to(arguments.kept)}: at {where}: {errors[0].message}")
    for failure in failures:
        print(f"FAIL: {failure}")
    print(f"{sum(checked.values())} reports that {len(checked)} tests left checked, {len(failures)} failed; "
          f"{changed} left out (changed by their test after rubicon wrote them)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
