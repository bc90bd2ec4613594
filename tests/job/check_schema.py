#!/usr/bin/python3
"""Checks configs/schema/wiresim-job.schema.json against the repository's job files.

Every configs/**/*.yaml must validate; every tests/job/malformed/*.yaml must not (each holds one
mistake a schema can see). Run from anywhere; exits 1 with a list of problems on failure.
Needs Debian's python3-jsonschema and python3-yaml.
"""
import pathlib
import re
import sys

import jsonschema
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML speaks YAML 1.1, where `off` is a boolean and `1e7` a string. The C++ loader
    (yaml-cpp, read as YAML 1.2 core schema) disagrees on both, so resolve plain scalars the
    1.2 way: only true/false are booleans, and floats may omit the dot."""


Yaml12Loader.yaml_implicit_resolvers = {
    key: [(tag, regexp) for tag, regexp in resolvers
          if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:float",
                         "tag:yaml.org,2002:int", "tag:yaml.org,2002:timestamp")]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:int", re.compile(r"^[-+]?[0-9]+$"), list("-+0123456789"))
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?)$"),
    list("-+.0123456789"))


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=Yaml12Loader)  # noqa: S506 - a SafeLoader subclass


def main():
    schema = json_load(ROOT / "configs" / "schema" / "wiresim-job.schema.json")
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    problems = []

    good = sorted((ROOT / "configs").rglob("*.yaml"))
    bad = sorted((ROOT / "tests" / "job" / "malformed").glob("*.yaml"))
    if len(good) < 5 or len(bad) < 10:
        problems.append(f"expected >= 5 configs and >= 10 malformed files, found {len(good)}, {len(bad)}")
    for path in good:
        for error in validator.iter_errors(load(path)):
            where = "/".join(str(p) for p in error.absolute_path)
            problems.append(f"{path.relative_to(ROOT)}: {where}: {error.message}")
    for path in bad:
        if validator.is_valid(load(path)):
            problems.append(f"{path.relative_to(ROOT)}: accepted by the schema but malformed")

    for p in problems:
        print(p)
    print(f"check_schema: {len(good)} configs valid, {len(bad)} malformed files rejected"
          if not problems else f"check_schema: {len(problems)} problems")
    return 1 if problems else 0


def json_load(path):
    import json
    with open(path, encoding="utf-8") as f:
        return json.load(f)


if __name__ == "__main__":
    sys.exit(main())
