"""The table of every predicate and action name of the corpus and example domains with its
default phrase (tests/data/default-wording/names.tsv), reviewed by reading.

    python tests/names_table.py      # rewrite the table (also done by update_goldens.py)

Each row holds where the name comes from, so the test reads only the table, never the corpus:
the phrases are recomputed from the names and parameters it stores. Rewriting it reads the
domains of each source that is present; a source that is absent (no ../shared) keeps its rows,
with their phrases recomputed, so the table never loses the corpus's names.
"""

from __future__ import annotations

import csv
import io
import sys
from pathlib import Path
from typing import NamedTuple

from aspexplain.pddl.domain import parse_domain
from aspexplain.pddl.model import TOTAL_COST
from aspexplain.words.lexicon import fill
from aspexplain.words.naming import action_template, predicate_template
from conftest import CORPUS, CORPUS_ADL, DATA, EXAMPLES, REPO

NAMES_TABLE = DATA / "default-wording" / "names.tsv"
SOURCES = {"corpus": CORPUS, "corpus-adl": CORPUS_ADL, "examples": EXAMPLES}
HEADER = ["source", "domain", "kind", "name", "parameters", "phrase", "negated"]


class Row(NamedTuple):
    source: str
    domain: str
    kind: str  # predicate or action
    name: str
    parameters: str  # `?o ?g`, as the domain names them

    def phrases(self) -> tuple[str, str]:
        """The default phrase (and, for a predicate, its negation) with the parameters'
        names in the slots."""
        params = self.parameters.split()
        if self.kind == "action":
            return fill(action_template(self.name, len(params)), params), ""
        return (fill(predicate_template(self.name, len(params)), params),
                fill(predicate_template(self.name, len(params), False), params))


def domain_rows(source: str, folder: Path) -> list[Row]:
    """The names of every domain.pddl one level below `folder`, in the domain's order."""
    rows = []
    for path in sorted(folder.glob("*/domain.pddl")):
        domain, _ = parse_domain(path.read_text(), str(path))
        for predicate in domain.predicates.values():
            if predicate.name.text.lower() != TOTAL_COST:
                rows.append(Row(source, path.parent.name, "predicate", predicate.name.text,
                                " ".join(p.name.text for p in predicate.parameters)))
        for action in domain.actions.values():
            rows.append(Row(source, path.parent.name, "action", action.name.text,
                            " ".join(p.name.text for p in action.parameters)))
    return rows


def read_table(path: Path = NAMES_TABLE) -> list[tuple[Row, tuple[str, str]]]:
    """The table's rows with the phrases it holds."""
    lines = list(csv.reader(io.StringIO(path.read_text()), delimiter="\t"))
    assert lines[0] == HEADER, lines[0]
    return [(Row(*line[:5]), (line[5], line[6])) for line in lines[1:]]


def render(rows: list[Row]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, delimiter="\t", lineterminator="\n")
    writer.writerow(HEADER)
    for row in rows:
        writer.writerow([*row, *row.phrases()])
    return out.getvalue()


def write_table() -> Path:
    kept = [row for row, _ in read_table()] if NAMES_TABLE.is_file() else []
    rows: list[Row] = []
    for source, folder in SOURCES.items():
        if any(folder.glob("*/domain.pddl")):
            rows += domain_rows(source, folder)
        else:
            print(f"no {source} at {folder}: its rows are kept", file=sys.stderr)
            rows += [row for row in kept if row.source == source]
    NAMES_TABLE.write_text(render(rows))
    return NAMES_TABLE


if __name__ == "__main__":
    print(f"wrote {write_table().relative_to(REPO)}")
