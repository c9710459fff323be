"""The commands the docs name are commands there are, with options they take."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import typer

from ember_tamp import paths
from ember_tamp.cli import app

# The journal keeps each session's commands as they ran that day; the pages that say how things
# are now must name commands that still exist.
PAGES = [paths.ROOT / "README.md", *(p for p in sorted((paths.ROOT / "docs").glob("*.md")) if p.name != "journal.md")]
OPTION = re.compile(r"--[a-z][a-z0-9-]*")


def _mentions(text: str) -> Iterator[str]:
    """Every `ember-tamp ...` of a page: lines of its code blocks and its inline code spans."""
    for block in re.findall(r"```[^\n]*\n(.*?)```", text, re.S):
        for line in block.replace("\\\n", " ").splitlines():
            line = line.strip()
            if line.startswith("ember-tamp "):
                yield line.split(" #")[0]
    prose = re.sub(r"```.*?```", "", text, flags=re.S).replace("\n", " ")
    yield from re.findall(r"`(ember-tamp [^`]+)`", prose)


def _problems(mention: str, root: Any) -> list[str]:
    words = mention.split()[1:]
    command = root  # a typer group or command (typer carries its own click)
    options = {o for p in root.params for o in p.opts}
    i = 0
    while i < len(words):
        word = words[i]
        if word.startswith("--") and command is root:  # a global option before the command, with its value
            if word not in options:
                return [f"{mention!r}: ember-tamp has no option {word}"]
            i += 2
            continue
        if hasattr(command, "commands") and "|" in word:  # `eval skills|tasks ...`: each of them
            return [p for alt in word.split("|") for p in _problems(mention.replace(word, alt, 1), root)]
        if hasattr(command, "commands") and re.fullmatch(r"[a-z][a-z-]*", word):
            sub = command.commands.get(word)
            if sub is None:
                return [f"{mention!r}: no command {word!r} (there are {', '.join(command.commands)})"]
            command, i = sub, i + 1
            continue
        break
    known = {o for p in command.params for o in (*p.opts, *p.secondary_opts)}
    return [
        f"{mention!r}: {command.name} has no option {o}" for o in OPTION.findall(" ".join(words[i:])) if o not in known
    ]


def test_every_command_the_docs_name_exists_with_the_options_they_give_it() -> None:
    root = typer.main.get_command(app)
    assert hasattr(root, "commands")
    found = [(page, m) for page in PAGES for m in _mentions(page.read_text())]
    assert len(found) > 100, "the pages name their commands"
    problems = [f"{Path(page).name}: {p}" for page, m in found for p in _problems(m, root)]
    assert problems == []
    # The check itself catches a renamed option and a misspelt command.
    assert _problems("ember-tamp eval tasks --method ember", root)
    assert _problems("ember-tamp evall skills", root)
    assert _problems("ember-tamp eval skills|tasks --rows x", root), "--rows is eval skills' alone"
    assert not _problems("ember-tamp --threads 1 eval tasks --methods oracle,oracle-grounded --trials 20", root)
