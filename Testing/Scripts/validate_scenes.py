#!/usr/bin/env python3
"""Checks Data/Scenes against the JSON Schema: every scene must validate, and every scene named
after --invalid must not (so the schema itself is tested, not just accepted).

Also checks that the scenes together use every key the schema defines, so that the gallery
exercises the whole format."""
import argparse
import json
import pathlib
import sys

import jsonschema


def keys_used(value, path, out):
    if isinstance(value, dict):
        for key, child in value.items():
            out.add(path + "." + key if path else key)
            keys_used(child, path + "." + key if path else key, out)
    elif isinstance(value, list):
        for child in value:
            keys_used(child, path + "[]", out)


def schema_keys(schema, node, path, out):
    node = resolve(schema, node)
    for key, child in node.get("properties", {}).items():
        if key in ("$schema", "type"):
            continue
        name = path + "." + key if path else key
        out.add(name)
        child = resolve(schema, child)
        if child.get("type") == "array" and "items" in child:
            schema_keys(schema, child["items"], name + "[]", out)
        else:
            schema_keys(schema, child, name, out)
    for alternative in node.get("oneOf", []):
        schema_keys(schema, alternative, path, out)


def resolve(schema, node):
    while isinstance(node, dict) and "$ref" in node:
        node = schema["$defs"][node["$ref"].split("/")[-1]]
    return node


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("schema")
    parser.add_argument("scenes")
    parser.add_argument("--invalid", nargs="*", default=[])
    args = parser.parse_args()
    schema = json.loads(pathlib.Path(args.schema).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = 0
    used = set()
    scenes = sorted(p for p in pathlib.Path(args.scenes).glob("*.json") if ".schema." not in p.name)
    for scene in scenes:
        data = json.loads(scene.read_text())
        keys_used(data, "", used)
        errors = list(validator.iter_errors(data))
        for error in errors:
            print(f"{scene.name}: {'/'.join(map(str, error.path))}: {error.message}")
        failures += bool(errors)
    for bad in args.invalid:
        if validator.is_valid(json.loads(pathlib.Path(bad).read_text())):
            print(f"{bad}: accepted by the schema, but it is invalid")
            failures += 1
    defined = set()
    schema_keys(schema, schema, "", defined)
    unused = sorted(k for k in defined - used if not k.startswith("$"))
    if unused:
        print("keys the schema defines that no scene of the gallery uses:\n  " + "\n  ".join(unused))
        failures += 1
    print(f"{len(scenes)} scenes, {len(args.invalid)} invalid ones, {len(defined)} keys: "
          f"{'ok' if not failures else str(failures) + ' problem(s)'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
