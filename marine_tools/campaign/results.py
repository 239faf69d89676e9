"""The result table of a campaign: one CSV row per run, appended as results arrive, resumable.

``OUT/results.csv`` has the columns ``run draw method <variables> <metrics> success error wall_time
host``; numbers are written with ``repr`` (shortest round-trip form, so a re-read float is the same
float), list-valued variables as JSON.  ``OUT/campaign.json`` holds the campaign's fingerprint and
columns: a directory holds one campaign, and a resumed run must be the same campaign (``--runs`` may
differ).  Each row is flushed when written; on resume a torn last line (the process was killed while
writing it) or a malformed row is dropped and that run is simply run again.  :meth:`ResultTable.close`
rewrites the file sorted by run index (a run written twice, e.g. re-run after an error, keeps its
last row), so the same campaign gives the same file whatever the number
of workers and the order of completion (``wall_time`` and ``host`` aside).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from marine_msgs_py.errors import ParameterError

__all__ = ["ResultTable", "columns_for", "is_number", "read_rows"]

TAIL = ("success", "error", "wall_time", "host")


def columns_for(variables: Iterable[str], metrics: Iterable[str]) -> list[str]:
    """Column order of a campaign's table."""
    return ["run", "draw", "method", *variables, *metrics, *TAIL]


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)
    return str(value)


def _parse(value: str) -> Any:
    """A cell back to int / float / bool / JSON / str ('' -> None)."""
    if value == "":
        return None
    if value in ("true", "false"):
        return value == "true"
    for kind in (int, float):
        try:
            return kind(value)
        except ValueError:
            pass
    if value[:1] in "[{":
        try:
            return json.loads(value)
        except json.JSONDecodeError:
            pass
    return value


def read_rows(path: str | Path) -> list[dict[str, Any]]:
    """Rows of a finished table, values parsed (what the summary, plots and tests read)."""
    with open(path, newline="") as f:
        return [{k: _parse(v) for k, v in row.items()} for row in csv.DictReader(f)]


class ResultTable:
    """Appends rows to ``OUT/results.csv`` and knows which runs are finished."""

    def __init__(self, out: str | Path, *, columns: list[str], fingerprint: str) -> None:
        self.out = Path(out)
        self.out.mkdir(parents=True, exist_ok=True)
        self.path = self.out / "results.csv"
        self.columns = columns
        meta_path = self.out / "campaign.json"
        meta = {"fingerprint": fingerprint, "columns": columns}
        if meta_path.exists():
            old = json.loads(meta_path.read_text())
            if old != meta:
                msg = (f"--out {self.out} holds results of a different campaign (or one with other --set "
                       f"values): choose another directory or delete it")
                raise ParameterError(msg)
        else:
            meta_path.write_text(json.dumps(meta, indent=1))
        self.rows: dict[int, list[str]] = self._read_complete_rows()
        self._rewrite(sorted(self.rows))
        self._file = open(self.path, "a", newline="")   # kept open for the table's lifetime
        self._writer = csv.writer(self._file)

    def _read_complete_rows(self) -> dict[int, list[str]]:
        if not self.path.exists():
            return {}
        text = self.path.read_text()
        if not text.endswith("\n"):                    # torn last line: killed while writing it
            text = text[: text.rfind("\n") + 1]
        records = list(csv.reader(io.StringIO(text)))
        if not records or records[0] != self.columns:
            return {}
        rows: dict[int, list[str]] = {}
        for record in records[1:]:
            if len(record) == len(self.columns) and record[0].isdigit():
                rows[int(record[0])] = record
        return rows

    def _rewrite(self, order: Iterable[int]) -> None:
        tmp = self.path.with_suffix(".csv.tmp")
        with open(tmp, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(self.columns)
            writer.writerows(self.rows[i] for i in order)
        os.replace(tmp, self.path)

    @property
    def finished(self) -> set[int]:
        """Run indices with a row."""
        return set(self.rows)

    @property
    def errored(self) -> set[int]:
        """Run indices whose row holds an error."""
        error = self.columns.index("error")
        return {i for i, record in self.rows.items() if record[error]}

    def append(self, row: Mapping[str, Any]) -> None:
        """Write one run's row now (flushed)."""
        unknown = sorted(set(row) - set(self.columns))
        if unknown:
            msg = f"row has columns {unknown} the table does not have"
            raise ParameterError(msg)
        record = [_cell(row.get(c)) for c in self.columns]
        self.rows[int(row["run"])] = record
        self._writer.writerow(record)
        self._file.flush()

    def close(self) -> None:
        """Close and rewrite the table sorted by run index."""
        self._file.close()
        self._rewrite(sorted(self.rows))


def is_number(value: Any) -> bool:
    """True for a finite int/float cell."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
