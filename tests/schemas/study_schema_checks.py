"""The study file's schema (docs/schemas/study.schema.json) against `rubicon study`'s reader, and
the table's (docs/schemas/study-table.schema.json) against what it writes.

Every shipped study (scenes/**/*.study.yaml) both accept; copies of one, each a change away, both
refuse, and rubicon's message says the reason the check expects. The study.json of every shipped
study, and of a sample of one, the table schema accepts. Called from schema_test.py.
"""

import json
import subprocess

import jsonschema
import yaml


def _rubicon_reads(rubicon, path):
    """(accepted, what rubicon printed): the study read and checked, its first variant printed, nothing run."""
    done = subprocess.run([rubicon, "study", str(path), "--print-variant", "0"], capture_output=True, text=True, errors="replace")
    return done.returncode == 0, done.stderr


def _changes():
    def set_key(key, value):
        return lambda study: study.__setitem__(key, value)

    def axis(key, value):
        return lambda study: study["axes"][0].__setitem__(key, value)

    return [
        ("an unknown key", set_key("axis", []), "unknown key 'axis' in the study"),
        ("no axes", lambda study: study.pop("axes"), "'axes'"),
        ("an empty list of axes", set_key("axes", []), "the study has no axes: the grid is empty"),
        ("an axis without values", axis("values", []), "has no values: the grid is empty"),
        ("an axis's values not a list", axis("values", 3), "must be a list"),
        ("an unknown key in an axis", axis("value", [1]), "unknown key 'value' in an axis"),
        ("a sample of none", set_key("sample", {"count": 0, "seed": 1}), "the sample's count must be at least 1"),
        ("a sample without a seed", set_key("sample", {"count": 1}), "'seed'"),
        ("an unknown figure", set_key("collect", ["makespan", "speed"]), "unknown figure 'speed'"),
    ]


def _validator(checks, name):
    schema = json.loads((checks.root / "docs" / "schemas" / f"{name}.schema.json").read_text(encoding="utf-8"))
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.exceptions.SchemaError as error:
        checks.fail(f"docs/schemas/{name}.schema.json is not a valid draft 2020-12 schema: {error.message}")
        return None
    return jsonschema.Draft202012Validator(schema)


def _check_tables(checks, studies):
    validator = _validator(checks, "study-table")
    if validator is None:
        return
    for index, path in enumerate(studies):
        out = checks.work / f"table-{index}"
        done = subprocess.run([checks.rubicon, "study", str(path), "-o", str(out), "-q"], capture_output=True, text=True, errors="replace")
        checks.expect(done.returncode == 0, f"{checks.relative(path)}: rubicon study failed: {done.stderr}")
        if done.returncode != 0:
            continue
        table = json.loads((out / "study.json").read_text(encoding="utf-8"))
        error = jsonschema.exceptions.best_match(validator.iter_errors(table))
        checks.expect(error is None, f"{checks.relative(path)}: its study.json does not match docs/schemas/study-table.schema.json: {error and error.message}")


def check_studies(checks):
    validator = _validator(checks, "study")
    if validator is None:
        return
    studies = sorted(checks.root.glob("scenes/**/*.study.yaml"))
    checks.expect(bool(studies), "no shipped study (scenes/**/*.study.yaml)")
    for path in studies:
        name = checks.relative(path)
        accepted, said = _rubicon_reads(checks.rubicon, path)
        checks.expect(accepted, f"{name}: a shipped study rubicon refuses: {said}")
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        error = jsonschema.exceptions.best_match(validator.iter_errors(data))
        checks.expect(error is None, f"{name}: rubicon accepts it, the study schema refuses it: {error and error.message}")
    if not studies:
        return
    _check_tables(checks, studies)
    good = yaml.safe_load(studies[0].read_text(encoding="utf-8"))
    good["base"] = str((studies[0].parent / good["base"]).resolve())  # the copies live elsewhere
    checks.changes_refused("study", good, _changes(), ".study.yaml", _rubicon_reads, validator)
