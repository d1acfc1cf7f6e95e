"""docs/spec.md is generated from the models and must match them exactly."""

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
