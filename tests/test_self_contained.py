"""The project stands alone: no file of it reads or points to a folder beside the checkout.

A user's clone has nothing next to it; data the tests and examples need ship in the repository
(`track/data/profiles`, `tests/data`) with their licence notices."""

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: the folder's name, assembled so that this file does not name it itself
NAME = "sha" + "red"
#: a path to that folder beside the checkout, in any spelling the code or docs could use
OUTSIDE = re.compile(rf"""(\.\./|/work/){NAME}\b|\b{NAME}/(seeds|data)\b|["']\.\.["']\s*[,/]\s*["']{NAME}["']|"""
                     rf"""/\s*["']{NAME}["']\s*/""")
SKIP_DIRS = {"results", "__pycache__", "build", "dist"}
TEXT = {".py", ".md", ".toml", ".txt", ".cfg", ".ini", ".json", ".yaml", ".yml", ".sh", ".csv", ""}


def _project_files():
    for path in REPO.rglob("*"):
        rel = path.relative_to(REPO)
        if any(p.startswith(".") and p != ".ci" or p in SKIP_DIRS or p.endswith(".egg-info") for p in rel.parts[:-1]):
            continue
        if path.is_file() and path.suffix in TEXT and path.stat().st_size < 2_000_000:
            yield rel, path


def test_no_file_names_a_folder_beside_the_checkout():
    hits = []
    for rel, path in _project_files():
        text = path.read_text(errors="replace")
        hits += [f"{rel}:{text.count(chr(10), 0, m.start()) + 1}: {m.group(0)!r}" for m in OUTSIDE.finditer(text)]
    assert not hits, "project files point outside the checkout:\n" + "\n".join(hits)


def test_the_pattern_catches_the_old_spellings():
    # the spellings that were in the project before the data moved in (issue 16)
    for bad in (f'Path(__file__).parents[3] / ".." / "{NAME}" / "data"', f"see ../{NAME}/CONVENTIONS.md",
                f"/work/{NAME}/FIELD-NOTES.md", f"({NAME}/seeds/002_*.txt)", f"`{NAME}/data/README.md`"):
        assert OUTSIDE.search(bad), bad
    assert not OUTSIDE.search(f"load {NAME} equally; {NAME} memory; a {NAME} 2-core machine")


def test_reference_data_ship_with_their_licence_notices():
    for folder in (REPO / "track" / "data" / "profiles", REPO / "tests" / "data" / "en15302"):
        notice = (folder / "NOTICE.md").read_text()
        assert "licence" in notice.lower() or "license" in notice.lower()
        for f in folder.rglob("*"):
            if f.is_file() and f.name != "NOTICE.md":
                assert f.name in notice or f.parent.name in notice, f"{f} is not named in {folder / 'NOTICE.md'}"
