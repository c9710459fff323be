"""Instance-level belief: bookkeeping of planned effects, revised by what the classifiers see.

The classifiers cannot tell object1 from object2 (the paper's limitation); they tell whether
*some* item rests on the desk, whether a drawer is open, whether the gripper holds something.
The executive keeps a belief over instances: the problem's ``:init``, then after every skill the
state the plan predicted. :func:`revise` then holds that belief against the readings:

1. **Fully observable atoms** (``(opened X)``, ``(grasped robot)``) take the classifiers'
   reading.
2. **A held item the classifiers no longer see held** was dropped: it goes to a location where
   the classifiers see an item the belief cannot account for, else to the desk.
3. **An item the classifiers see held, though the belief holds none,** was picked up: the belief
   takes it from a visible location where the classifiers no longer see an item.
4. **An observable location that looks empty** (the desk; a drawer or the cabinet while open)
   loses the items the belief put there: to the gripper if rule 3 applies, else to a location
   with an unexplained item, else the desk unless the desk looks empty too; where every reading
   says the item is nowhere else, the belief keeps it where it was (an item missing from the
   desk itself stays too).
5. **A marker believed inserted, with no marker seen in the holder,** fell beside it: it is
   believed in the left drawer. The holder stands in that drawer, so this needs it open
   (:func:`visible`, the audit's rule too).

Closed drawers and a closed cabinet are not observable: what the belief puts there stays. An
unknown reading (inside the unknown band) changes nothing; the executive looks again.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable

LOCATIONS = ("desk", "left-drawer", "right-drawer", "cabinet")
CONTAINERS = ("left-drawer", "right-drawer", "cabinet")


def hidden_by(atom: str) -> str | None:
    """The drawer or the cabinet that, shut, hides what decides a location-level ``atom``.

    ``(at ? X)`` for a drawer or the cabinet: X; ``(inserted ?)``: the left drawer, where the holder
    stands; every other atom: none, the cameras always see it.
    """
    words = atom.strip("()").split()
    if words[0] == "at" and words[-1] in CONTAINERS:
        return words[-1]
    return "left-drawer" if words[0] == "inserted" else None


def visible(atom: str, state: Collection[str]) -> bool:
    """Whether the cameras see what decides ``atom`` in a state (its true atoms): ``hidden_by`` open."""
    door = hidden_by(atom)
    return door is None or f"(opened {door})" in state


def _held(atoms: set[str]) -> list[str]:
    return [a.split()[1] for a in atoms if a.startswith("(in ")]


def _at(atoms: set[str], loc: str) -> list[str]:
    return [a.split()[1] for a in atoms if a.startswith("(at ") and a.endswith(f" {loc})")]


def revise(belief: Iterable[str], readings: dict[str, bool | None]) -> tuple[frozenset[str], list[str]]:
    """The belief revised by location-level readings, and a sentence for each revision.

    Args:
        belief: instance-level true atoms, e.g. ``(at object1 desk)``.
        readings: the classifiers' verdict per registry atom, e.g. ``{"(at ? desk)": False}``;
            None for unknown.

    """
    atoms = set(belief)
    notes: list[str] = []

    def seen(atom: str) -> bool | None:
        return readings.get(atom)

    for loc in CONTAINERS:  # rule 1
        r = seen(f"(opened {loc})")
        if r is not None and r != (f"(opened {loc})" in atoms):
            (atoms.add if r else atoms.discard)(f"(opened {loc})")
            notes.append(f"{loc} is {'open' if r else 'closed'}, unlike the plan's prediction")

    def observable(loc: str) -> bool:
        return loc == "desk" or f"(opened {loc})" in atoms

    def unexplained() -> str | None:
        for loc in LOCATIONS:
            if observable(loc) and seen(f"(at ? {loc})") is True and not _at(atoms, loc):
                return loc
        return None

    held_seen = seen("(in ? robot)")
    if held_seen is None:
        held_seen = seen("(grasped robot)")
    if held_seen is False:  # rule 2
        for item in _held(atoms):
            atoms -= {f"(in {item} robot)", "(grasped robot)"}
            loc = unexplained() or "desk"
            atoms.add(f"(at {item} {loc})")
            notes.append(f"{item} is no longer held: believed at the {loc}")
    for loc in LOCATIONS:  # rules 3 and 4
        if not observable(loc) or seen(f"(at ? {loc})") is not False:
            continue
        for item in _at(atoms, loc):
            atoms.discard(f"(at {item} {loc})")
            if held_seen is True and not _held(atoms):
                atoms |= {f"(in {item} robot)", "(grasped robot)"}
                notes.append(f"{item} is no longer at the {loc}: believed held")
            else:
                to = unexplained() or ("desk" if seen("(at ? desk)") is not False else loc)
                atoms.add(f"(at {item} {to})")
                if to == loc:  # nowhere else explains it: the belief stands, and says so
                    notes.append(f"{item} is not seen at the {loc}, and nothing else explains it: still believed there")
                else:
                    notes.append(f"{item} is no longer at the {loc}: believed at the {to}")
    if held_seen is True and not _held(atoms) and seen("(grasped robot)") is not False:
        notes.append("the gripper holds something the belief cannot name; the belief is left as it is")
    if visible("(inserted ?)", atoms) and seen("(inserted ?)") is False:  # rule 5
        for a in [a for a in atoms if a.startswith("(inserted ")]:
            marker = a.split()[1].rstrip(")")
            atoms.discard(a)
            atoms.add(f"(at {marker} left-drawer)")
            notes.append(f"{marker} is not in the holder: believed in the left drawer")
    return frozenset(atoms), notes
