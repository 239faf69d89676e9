"""Every file the code and docs cite exists, and nothing cites what a reader of this repository lacks.

Scans the tracked text files (code, docs, scenarios, campaigns, scripts): a cited ``docs/*.md``, vehicle
README, benchmark result, test or script path must exist, a relative Markdown link must resolve, and no file
may point outside the repository (``../shared``) or at a work item (an issue or session number).
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TEXT_SUFFIXES = {".py", ".md", ".yaml", ".yml", ".txt", ".sh", ".toml", ".cfg"}
#: Paths of this repository as code and docs cite them.
CITED_PATH = re.compile(r"(?<![\w./-])((?:docs|bench|scripts|tests|scenarios|campaigns|bags|ros|marine_\w+"
                        r"|plant_sim_node|guidance_node|controller_nodes|allocator_node)/[\w./-]*\.(?:md|py|sh|yaml))\b")
MARKDOWN_LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")
WORK_ITEM = re.compile(r"\.\./shared|\b[Ii]ssue #?\d+|\b[Ss]ession \d+|\b[Ss]top \d+\b|\bSPEC(?:\.md| \d)")


#: Cited but not tracked: written by the build (setup.py).
GENERATED = {"marine_msgs_py/_build.py"}
#: Dated logs that cite the scripts of the commit they were measured at.
HISTORY = ("bench/results/",)


def _tracked_text_files() -> list[Path]:
    names = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    return [ROOT / n for n in names if Path(n).suffix in TEXT_SUFFIXES and (ROOT / n).is_file()]


FILES = _tracked_text_files()


def test_the_scan_sees_the_repository() -> None:
    assert len(FILES) > 200 and ROOT / "README.md" in FILES


def test_every_cited_path_exists() -> None:
    missing = sorted({f"{f.relative_to(ROOT)}: {m}" for f in FILES
                      if not str(f.relative_to(ROOT)).startswith(HISTORY)
                      for m in CITED_PATH.findall(f.read_text()) if m not in GENERATED and not (ROOT / m).exists()})
    assert not missing, "\n".join(missing)


@pytest.mark.parametrize("path", [f for f in FILES if f.suffix == ".md"], ids=lambda f: str(f.relative_to(ROOT)))
def test_relative_markdown_links_resolve(path: Path) -> None:
    broken = [link for link in MARKDOWN_LINK.findall(path.read_text())
              if "://" not in link and not link.startswith("mailto:") and not (path.parent / link).exists()]
    assert not broken, broken


def test_nothing_cites_a_work_item_or_a_file_outside_the_repository() -> None:
    this = Path(__file__).resolve()
    found = sorted(f"{f.relative_to(ROOT)}:{i}: {line.strip()[:100]}" for f in FILES if f != this
                   for i, line in enumerate(f.read_text().splitlines(), 1) if WORK_ITEM.search(line))
    assert not found, "\n".join(found)
