"""Synthetic scale-up of a FOON: N copies whose intermediate objects are distinct per copy.

Copy 0 is the FOON itself. In copy k > 0 every object that is neither a kitchen item nor a bare
tool gets one more state, ``copy k``; labels, containers and ingredients stay, so the utensil rule
and the structure of every tree are the same in every copy, while kitchen items are shared. The
result loads, derives and plans like N independent universal FOONs over one kitchen.

    python bench/scaleup.py ../shared/foon/universal 100 /tmp/foon-100x
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from foonkb.loader.read import read_foon_paths

from foonkb.foon.json_form import read_object_list
from foonkb.foon.model import FoonObject
from foonkb.foon.writers import foon_text


def write_scaled_foon(universal_dir: Path, copies: int, out_dir: Path) -> Path:
    """Write ``out_dir`` with ``FOON.txt`` (``copies`` copies) and the side files of the original."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for name in ("kitchen.json", "goal_nodes.json", "utensils.txt", "motion.txt"):
        if (universal_dir / name).exists():
            shutil.copy(universal_dir / name, out_dir / name)
    kitchen = {obj.key for obj, _ in read_object_list(universal_dir / "kitchen.json", "kitchen")}
    units = [u for source in read_foon_paths([universal_dir / "FOON.txt"]) for u in source.units]

    def renamed(obj: FoonObject, copy: int) -> FoonObject:
        if copy == 0 or obj.key in kitchen or obj.is_bare_tool:
            return obj
        return FoonObject(obj.label, obj.states + (f"copy {copy}",), obj.ingredients, obj.container)

    with (out_dir / "FOON.txt").open("w", encoding="utf-8") as out:
        for copy in range(copies):
            text = foon_text(
                ([renamed(o, copy) for o in u.inputs], u.motion, [renamed(o, copy) for o in u.outputs]) for u in units
            )
            out.write(text if copy == 0 else text.removeprefix("//\n"))
    return out_dir


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    print(write_scaled_foon(Path(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])))
