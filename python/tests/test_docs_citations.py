"""One source per citation: the registry row. docs/algorithms/README.md's planner table must
have a row for every built-in planner whose paper cell is the registry's citation exactly,
pointing at a page that exists."""
import pathlib

import centibug

DOCS = pathlib.Path(__file__).resolve().parent.parent.parent / "docs" / "algorithms"


def planner_rows():
    rows = {}
    for line in (DOCS / "README.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0].startswith("`") and cells[0].endswith("`"):
            rows[cells[0].strip("`")] = cells
    return rows


def test_every_planner_has_its_registry_citation_in_the_docs():
    rows = planner_rows()
    builtins = [p for p in centibug.planners() if p["builtin"]]
    assert len(builtins) >= 11
    for planner in builtins:
        name = planner["name"]
        assert name in rows, f"docs/algorithms/README.md has no row for {name}"
        _, _, paper, page = rows[name]
        assert paper == planner["citation"], name
        target = page[page.index("(") + 1:page.index(")")].split("#")[0]
        assert (DOCS / target).is_file(), (name, target)


def test_the_docs_table_names_no_planner_that_is_gone():
    names = {p["name"] for p in centibug.planners()}
    assert set(planner_rows()) <= names
