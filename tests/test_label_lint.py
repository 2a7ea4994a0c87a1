"""The label lint (queries/analytics/label_lint.sql): names one edit away from a name more objects
use, plurals left out (issue 25).
"""

from __future__ import annotations

import duckdb


def test_label_lint_finds_the_cut_off_glass_and_no_plural(universal_con):
    from foonkb.runtime.resources import query_text

    rows = universal_con.execute(query_text("analytics/label_lint.sql")).fetchall()
    assert ("drinking glas", 12, "drinking glass", 15) in rows
    assert ("lemon gras", 7, "lemon grass", 11) in rows
    assert len(rows) == 11
    suspects = {r[0] for r in rows} | {r[2] for r in rows}
    assert not {"egg", "eggs", "batter", "butter"} & suspects


def test_label_lint_on_a_small_table():
    from foonkb.runtime.resources import query_text

    con = duckdb.connect()
    con.execute("create table objects (object_id integer, label varchar, container varchar)")
    con.execute("create table object_ingredients (object_id integer, position integer, ingredient varchar)")
    con.execute(
        "insert into objects values (1, 'egg', null), (2, 'eggs', null), (3, 'eggs', null), (4, 'whisk', 'mixing bowl'),"
        " (5, 'whisk', 'mixing bowl'), (6, 'spoon', 'mixing bowls'), (7, 'batter', null), (8, 'butter', null), (9, 'butter', null)"
    )
    con.execute("insert into object_ingredients values (4, 0, 'choocolate'), (5, 0, 'chocolate'), (6, 0, 'chocolate')")
    rows = con.execute(query_text("analytics/label_lint.sql")).fetchall()
    assert rows == [("choocolate", 1, "chocolate", 2)]
