#!/usr/bin/env python3
"""The JSON Schemas of docs/schemas/ against rubicon's own loader and writer.

- Every schema is a valid draft 2020-12 schema.
- Every shipped task plan and robot file (scenes/, robots/, tests/data/) that `rubicon validate`
  accepts, the schema accepts too: a schema stricter than the loader would refuse good files.
- Files the loader refuses for a structural reason (an unknown key, a missing one, a value of the
  wrong shape), shipped and made here one change away from a good file, the schema refuses too,
  and the loader's message says the reason the test expects (so the change is what it refuses).
- The report.json of every shipped scene's `simulate` and `check --json`, and every report.json
  already under --reports-under (run folders other tests left), the report schema accepts.

Usage: schema_test.py --rubicon PROGRAM --root SOURCE_ROOT [--reports-under DIR] [--jobs N]
Exit 0 when everything holds, 1 with each failure on its own line otherwise.
"""

import argparse
import concurrent.futures
import copy
import json
import math
import pathlib
import subprocess
import sys
import tempfile

import jsonschema
import yaml

from study_schema_checks import check_studies


class NotDataModel(Exception):
    """A file that has no JSON data model: not YAML, duplicate keys, NaN or infinity."""


class _StrictLoader(yaml.SafeLoader):
    """YAML as rubicon's loader reads it, into JSON's data model.

    Duplicate keys are refused (JSON objects have none, and rubicon refuses them); timestamps stay
    text (rubicon has no dates: `2026-01-01` is a string to it).
    """


_StrictLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:timestamp"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


def _construct_mapping(loader, node, deep=False):
    loader.flatten_mapping(node)
    mapping = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if not isinstance(key, (str, int, float, bool)) or isinstance(key, bool):
            raise NotDataModel(f"line {key_node.start_mark.line + 1}: a key must be a plain name")
        key = str(key)
        if key in mapping:
            raise NotDataModel(f"line {key_node.start_mark.line + 1}: duplicate key '{key}'")
        mapping[key] = loader.construct_object(value_node, deep=deep)
    return mapping


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _check_finite(value, where="the document"):
    if isinstance(value, float) and not math.isfinite(value):
        raise NotDataModel(f"{where}: {value} is not a JSON number")
    if isinstance(value, dict):
        for key, item in value.items():
            _check_finite(item, key)
    elif isinstance(value, list):
        for item in value:
            _check_finite(item, where)


def data_model(path):
    """The file's content as JSON data, or NotDataModel."""
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as error:
        raise NotDataModel(f"not UTF-8: {error}") from error
    if "\0" in text:
        raise NotDataModel("a binary file")
    try:
        value = yaml.load(text, Loader=_StrictLoader)  # a JSON document is YAML too
    except yaml.YAMLError as error:
        raise NotDataModel(f"not YAML: {error}") from error
    _check_finite(value)
    return value


def first_error(validator, value):
    """None where the value is valid, else the most relevant error as one line."""
    error = jsonschema.exceptions.best_match(validator.iter_errors(value))
    if error is None:
        return None
    where = "/".join(str(p) for p in error.absolute_path) or "(top)"
    return f"{where}: {error.message}"


def schema_verdict(validator, path):
    try:
        value = data_model(path)
    except NotDataModel as why:
        return str(why)
    return first_error(validator, value)


def rubicon_validate(rubicon, path):
    """(accepted, what rubicon printed)."""
    done = subprocess.run([rubicon, "validate", str(path)], capture_output=True, text=True, errors="replace")
    return done.returncode == 0, done.stdout + done.stderr


# Shipped files the loader refuses for a reason the schema states too (the rest of
# tests/data/bad-input/ are refused for reasons only the loader can see: units, ranges, references,
# cycles, missing files, or a YAML/JSON syntax error, which has no data model to check).
STRUCTURAL_PLANS = [
    "plan/unknown-key.plan.yaml", "plan/wrong-type.plan.yaml", "plan/not-a-mapping.plan.yaml",
    "plan/empty.plan.yaml", "plan/empty-comments.plan.yaml", "plan/duplicate-key.plan.yaml",
    "plan/planner-unknown.plan.yaml", "plan/planner-budget-zero.plan.yaml",
    "plan/planner-budget-negative.plan.yaml", "plan/planner-seed.plan.yaml",
    "plan/planner-on-crew.plan.yaml", "plan/unknown-dimension-crew.plan.yaml",
    "plan/infinity.plan.yaml", "plan/nan.plan.yaml",
    "plan-json/unknown-key.plan.json", "plan-json/empty-object.plan.json",
    "plan-json/not-an-object.plan.json", "plan-json/duplicate-key.plan.json",
]
STRUCTURAL_ROBOTS = [
    "robot/unknown-key.robot.yaml", "robot/wrong-type.robot.yaml", "robot/empty.robot.yaml",
    "robot/empty-comments.robot.yaml", "robot/duplicate-key.robot.yaml",
    "robot/syntax-dimension.robot.yaml", "robot/unknown-dimension-name.robot.yaml",
    "robot/infinity.robot.yaml",
]


def _plan_changes():
    """(what, change to good.plan.yaml's data, what the loader's message says)."""

    def component(plan):
        return plan["components"]["W-panel"]

    def set_in(getter, key, value):
        return lambda plan: getter(plan).__setitem__(key, value)

    def remove(getter, key):
        return lambda plan: getter(plan).pop(key)

    return [
        ("a misspelt component key", set_in(component, "hould", "translate(0, 0, 1)"), "unknown key 'hould'"),
        ("a component without its delivery", remove(component, "delivery"), "needs 'delivery'"),
        ("a box of two sides", set_in(component, "box", [5, 0.18]), "a box is a list of three side lengths"),
        ("a component with mass and density", set_in(component, "mass", "3 t"), "exactly one of mass or density"),
        ("a colour by name", set_in(component, "colour", "red"), "a colour is written '#rrggbb'"),
        ("a crew with a planner", set_in(lambda p: p["agents"]["crew"], "planner", "RRTConnect"), "'crew' is a crew"),
        ("a crew of nobody", set_in(lambda p: p["agents"]["crew"], "crew", 0), "a crew's size is a whole number"),
        ("go_home without a home", set_in(lambda p: p["agents"]["crane"], "go_home", "after_each_task"), "needs a 'home'"),
        ("a robot task with a duration", set_in(lambda p: p["tasks"][0], "duration", "1 h"), "'duration' is for crew tasks"),
        ("a keep-out zone active sometimes",
         lambda p: p.__setitem__("keep_out", {"zone": {"box": [1, 1, 1], "active": "sometimes"}}), "'active' can only be 'always'"),
        ("a planner budget of text",
         set_in(lambda p: p["agents"]["crane"], "planner", {"algorithm": "RRT", "budget": "many"}), "a planner's budget"),
        ("a lift threshold as a plain number", lambda p: p.__setitem__("lifts", {"warning": 0.75}), "must be a percentage"),
        ("no tasks", remove(lambda p: p, "tasks"), "needs 'tasks'"),
    ]


def _robot_changes():
    def parts(robot):
        return robot["parts"]

    def x(robot):
        return robot["tool"]["parameters"]["x"]

    return [
        ("a misspelt part key", lambda r: parts(r)["hook"].__setitem__("colr", "#ff0000"), "unknown key 'colr'"),
        ("a parameter without its step", lambda r: x(r).pop("step"), "needs 'step'"),
        ("a part of two shapes", lambda r: parts(r)["hook"].__setitem__("cylinder", {"radius": 1, "length": 1}), "needs exactly one of"),
        ("a load without its maximum", lambda r: r["load"].pop("max"), "needs 'max'"),
        ("a frame named base", lambda r: r["frames"].__setitem__("base", "translate(0, 0, 1)"), "built-in frame"),
        ("a parameter w", lambda r: r["tool"]["parameters"].__setitem__("w", dict(x(r))), "unknown parameter 'w'"),
        ("a rope without its radius", lambda r: parts(r)["rope"]["rope"].pop("radius"), "needs 'radius'"),
        ("no parts", lambda r: r.pop("parts"), "needs 'parts'"),
    ]


class Checks:
    def __init__(self, rubicon, root, work):
        self.rubicon = rubicon
        self.root = root
        self.work = work
        self.failures = []
        self.passed = 0
        schemas = root / "docs" / "schemas"
        self.validators = {}
        for name in ("task-plan", "robot-file", "report", "ifc-site"):
            schema = json.loads((schemas / f"{name}.schema.json").read_text(encoding="utf-8"))
            try:
                jsonschema.Draft202012Validator.check_schema(schema)
            except jsonschema.exceptions.SchemaError as error:
                self.fail(f"docs/schemas/{name}.schema.json is not a valid draft 2020-12 schema: {error.message}")
            self.validators[name] = jsonschema.Draft202012Validator(schema)

    def fail(self, message):
        self.failures.append(message)

    def expect(self, condition, message):
        if condition:
            self.passed += 1
        else:
            self.fail(message)

    def relative(self, path):
        try:
            return str(path.relative_to(self.root))
        except ValueError:
            return str(path)

    def shipped_inputs(self, jobs):
        plans = sorted({*self.root.glob("scenes/**/*.plan.yaml"), *self.root.glob("tests/data/**/*.plan.yaml"),
                        *self.root.glob("tests/data/**/*.plan.json")})
        robots = sorted({*self.root.glob("robots/**/*.robot.yaml"), *self.root.glob("tests/data/**/*.robot.yaml")})
        inputs = [(p, "task-plan") for p in plans] + [(r, "robot-file") for r in robots]
        with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
            accepted = list(pool.map(lambda item: rubicon_validate(self.rubicon, item[0])[0], inputs))
        structural = {self.root / "tests/data/bad-input" / f for f in STRUCTURAL_PLANS + STRUCTURAL_ROBOTS}
        for (path, kind), loader_accepts in zip(inputs, accepted):
            why = schema_verdict(self.validators[kind], path)
            name = self.relative(path)
            if loader_accepts:
                self.expect(why is None, f"{name}: rubicon accepts it, the {kind} schema refuses it: {why}")
            if path in structural:
                self.expect(not loader_accepts, f"{name}: rubicon accepts it (the test expects a refusal)")
                self.expect(why is not None, f"{name}: rubicon refuses it for its structure, the {kind} schema accepts it")
            if "bad-input" not in path.parts:
                self.expect(loader_accepts, f"{name}: a shipped file rubicon refuses")
        for missing in sorted(p for p in structural if not p.is_file()):
            self.fail(f"{self.relative(missing)}: listed as a structural case, but there is no such file")

    def changed_files(self):
        """Good files one change away from refusal: refused by both, for the change's reason."""
        bad_input = self.root / "tests" / "data" / "bad-input"
        for kind, good_name, changes in (("task-plan", "plan/good.plan.yaml", _plan_changes()),
                                         ("robot-file", "robot/good.robot.yaml", _robot_changes())):
            good = data_model(bad_input / good_name)
            if kind == "task-plan":  # the copies live elsewhere: their robot and script by absolute path
                for agent in good["agents"].values():
                    for key in ("robot", "behaviour"):
                        if key in agent:
                            agent[key] = str((bad_input / "plan" / agent[key]).resolve())
            suffix = ".plan.yaml" if kind == "task-plan" else ".robot.yaml"
            base = self.work / f"unchanged{suffix}"
            base.write_text(yaml.safe_dump(good, sort_keys=False), encoding="utf-8")
            accepted, said = rubicon_validate(self.rubicon, base)
            self.expect(accepted, f"{good_name}, rewritten, is refused by rubicon (the changes start from it): {said}")
            self.expect(first_error(self.validators[kind], good) is None, f"{good_name}: the {kind} schema refuses it")
            self.changes_refused(kind, good, changes, suffix, rubicon_validate, self.validators[kind])

    def changes_refused(self, label, good, changes, suffix, read, validator):
        """Each change of a good file: rubicon (`read(rubicon, path)`) refuses it saying its reason,
        and the schema refuses it too."""
        for index, (what, change, reason) in enumerate(changes):
            data = copy.deepcopy(good)
            change(data)
            path = self.work / f"change-{index}{suffix}"
            path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
            accepted, said = read(self.rubicon, path)
            self.expect(not accepted and reason in said, f"{label}, {what}: rubicon should refuse it saying \"{reason}\"; it said: {said}")
            self.expect(first_error(validator, data) is not None, f"{label}, {what}: the schema accepts it")

    def ifc_side_files(self):
        """The side files of `rubicon import ifc`: those of tests/data/ifc/ both accept (imported
        with kinds.ifc), those of tests/data/ifc/bad/ both refuse."""
        folder = self.root / "tests" / "data" / "ifc"
        model = folder / "kinds.ifc"
        for index, side in enumerate(sorted(folder.glob("**/*.ifc-site.yaml"))):
            plan = self.work / f"ifc-{index}" / "side.plan.yaml"
            plan.parent.mkdir(parents=True, exist_ok=True)
            imported = subprocess.run([self.rubicon, "-q", "import", "ifc", str(model), "--site", str(side), "-o", str(plan)],
                                      capture_output=True, text=True, errors="replace")
            why = schema_verdict(self.validators["ifc-site"], side)
            name = self.relative(side)
            if "bad" in side.relative_to(folder).parts:
                self.expect(imported.returncode == 2, f"{name}: rubicon import ifc accepts it (the test expects a refusal)")
                self.expect(why is not None, f"{name}: rubicon refuses it, the ifc-site schema accepts it")
            else:
                self.expect(imported.returncode == 0, f"{name}: rubicon import ifc refuses it: {imported.stderr}")
                self.expect(why is None, f"{name}: rubicon accepts it, the ifc-site schema refuses it: {why}")

    def reports(self, jobs, reports_under):
        plans = sorted({*self.root.glob("scenes/**/*.plan.yaml"), *self.root.glob("tests/data/plans/*.plan.yaml")})

        def run(index_plan):
            index, plan = index_plan
            out = self.work / f"run-{index}"
            simulated = subprocess.run([self.rubicon, "-q", "simulate", str(plan), "-o", str(out), "--no-replay"],
                                       capture_output=True, text=True, errors="replace")
            checked = subprocess.run([self.rubicon, "check", str(plan), "--json"], capture_output=True, text=True, errors="replace")
            return plan, out, simulated, checked

        with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
            runs = list(pool.map(run, enumerate(plans)))
        report_schema = self.validators["report"]
        for plan, out, simulated, checked in runs:
            name = self.relative(plan)
            report = out / "report.json"
            if simulated.returncode not in (0, 1) or not report.is_file():
                self.fail(f"{name}: simulate exited {simulated.returncode}: {simulated.stderr}")
                continue
            why = first_error(report_schema, json.loads(report.read_text(encoding="utf-8")))
            self.expect(why is None, f"{name}: its simulate report.json does not match docs/schemas/report.schema.json: {why}")
            if checked.returncode not in (0, 1):
                self.fail(f"{name}: check --json exited {checked.returncode}: {checked.stderr}")
                continue
            why = first_error(report_schema, json.loads(checked.stdout))
            self.expect(why is None, f"{name}: its check --json report does not match docs/schemas/report.schema.json: {why}")
        if reports_under:
            for report in sorted(pathlib.Path(reports_under).glob("**/report.json")):
                try:
                    value = json.loads(report.read_text(encoding="utf-8"))
                except (OSError, ValueError):
                    continue  # a run another test is writing, or a deliberately broken one
                if not isinstance(value, dict) or value.get("format") != "rubicon report 1" or "tests/data" in str(report):
                    continue
                why = first_error(report_schema, value)
                self.expect(why is None, f"{report}: does not match docs/schemas/report.schema.json: {why}")
        return len(runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rubicon", required=True)
    parser.add_argument("--root", required=True, type=pathlib.Path)
    parser.add_argument("--reports-under", help="also check every report.json under this folder")
    parser.add_argument("--jobs", type=int, default=2)
    arguments = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="rubicon-schema-test-") as work:
        checks = Checks(arguments.rubicon, arguments.root.resolve(), pathlib.Path(work))
        checks.shipped_inputs(arguments.jobs)
        checks.changed_files()
        checks.ifc_side_files()
        check_studies(checks)
        simulated = checks.reports(arguments.jobs, arguments.reports_under)
    for failure in checks.failures:
        print(f"FAIL: {failure}")
    print(f"{checks.passed} checks passed, {len(checks.failures)} failed ({simulated} plans simulated)")
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())
