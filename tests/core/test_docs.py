"""docs/spec.md is generated from the models and must match them exactly."""

import json
import re

from support import ROOT

from pct_core.binding.docs import json_schema, markdown_reference


def test_spec_reference_is_up_to_date():
    committed = (ROOT / "docs" / "spec.md").read_text(encoding="utf-8")
    assert committed == markdown_reference(), (
        "docs/spec.md is out of date: regenerate it with `pct schema --markdown > docs/spec.md`")


def test_every_schema_property_is_documented():
    schema = json_schema()
    doc = markdown_reference()
    sections = {"HierarchySpec": schema, **schema["$defs"]}
    for model, body in sections.items():
        assert f"## {model}" in doc
        for key in body.get("properties", {}):
            assert f"| `{key}` |" in doc, f"{model}.{key} missing from docs/spec.md"


def test_the_schema_takes_a_reorganisation_factor_written_as_a_number():
    """``error_of: {distance: 2}`` and ``over_limit: {position: 5}`` are what the YAML reader
    takes: the schema an editor checks against takes the number too, beside the mapping."""
    section = json_schema()["$defs"]["ReorganisationSpec"]["properties"]
    for key in ("error_of", "over_limit"):
        text = json.dumps(section[key])
        mapping = re.search(r'"patternProperties": \{"[^"]+": (\{"anyOf": \[\{[^}]*\})', text)
        assert mapping is not None, key
        assert '"type": "number"' in mapping.group(1), key
