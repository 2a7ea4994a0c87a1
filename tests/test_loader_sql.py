"""The SQL loader against the Python reference: the same tables from every file of ../shared/foon.

``foonkb load`` parses FOON text in DuckDB (``queries/load/text_parse.sql``) and normalises in
DuckDB (``queries/load/normalise.sql``); the Python parser and normaliser (``foonkb/foon/text_form.py``,
``tests/oracle/normalise.py``) are the reference. Checked here:

* every folder of the shared corpus gives the same base tables, row for row, both ways;
* the SQL parser really reads the corpus (it hands back only the files with a bad block, which
  the Python parser must word), so the comparison is not between two runs of the Python parser;
* for any text (hypothesis), the SQL parser either hands the file back or stages exactly what
  the Python parser reads, and it never accepts a file the Python parser rejects.
"""

from __future__ import annotations

from pathlib import Path

import duckdb
import pytest
from conftest import FOON, need_shared
from foonkb.loader import BASE_TABLES, load
from foonkb.loader.loading import Sidecars, find_sidecars, not_foon_files
from foonkb.loader.read import expand_paths, read_foon_file
from foonkb.loader.stage import create_staging, drop_staging, stage_sources
from foonkb.loader.text_sql import TextFile, sql_readable, stage_text_files
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from oracle.store import load_database, read_knowledge_base

from foonkb.runtime.errors import InputError

STAGED = ("staged_sources", "staged_units", "staged_objects", "staged_warnings")

# Every folder of FOON files in the shared corpus, and whether it needs --skip-bad-blocks.
FOLDERS = {
    "universal": False,
    "universal-numbered": False,
    "universal-2022": False,
    "subgraphs/json": False,
    "subgraphs/txt": True,
    "foon-111": True,
}
# The text files of the corpus with a bad block (a missing //, a block without motion): the
# only ones the SQL parser hands to the Python parser.
BAD_BLOCK_FILES = {
    "foon-111/0083-pastel-fried_savory_pastry.txt",
    "subgraphs/txt/0032-cheeseburger.txt",
    "subgraphs/txt/0083-pastel-fried_savory_pastry.txt",
}


def tables(db: Path) -> dict[str, list[tuple]]:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return {t: con.execute(f'select * from "{t}"').fetchall() for t in BASE_TABLES}
    finally:
        con.close()


def reference_tables(paths: list[Path], db: Path, skip: bool) -> dict[str, list[tuple]]:
    found = find_sidecars(paths, Sidecars())
    kb = read_knowledge_base(paths, Sidecars(), skip_bad_blocks=skip)
    load_database(kb, db, {role: str(p) for role, p in found.__dict__.items() if p is not None})
    return tables(db)


@pytest.mark.slow  # every folder of the shared corpus
@pytest.mark.parametrize("folder", sorted(FOLDERS))
def test_every_folder_gives_the_reference_tables(folder, tmp_path):
    need_shared()
    paths = [FOON / folder]
    load(paths, tmp_path / "sql.duckdb", skip_bad_blocks=FOLDERS[folder])
    expected = reference_tables(paths, tmp_path / "python.duckdb", FOLDERS[folder])
    got = tables(tmp_path / "sql.duckdb")
    assert sum(len(rows) for rows in got.values()) > 10_000
    for table in BASE_TABLES:
        assert got[table] == expected[table], table


@pytest.mark.slow  # the whole corpus, or hundreds of generated files
def test_the_whole_corpus_at_once_gives_the_reference_tables(tmp_path):
    """Identity across files and forms: every folder in one load."""
    need_shared()
    paths = [FOON / folder for folder in sorted(FOLDERS)]
    load(paths, tmp_path / "sql.duckdb", skip_bad_blocks=True)
    expected = reference_tables(paths, tmp_path / "python.duckdb", True)
    assert tables(tmp_path / "sql.duckdb") == expected


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_sql_parser_reads_every_text_file_but_the_bad_blocks():
    need_shared()
    def foon_files(folder: Path) -> list[Path]:
        return expand_paths([folder], not_foon_files([folder], find_sidecars([folder], Sidecars())))

    files = [p for folder in FOLDERS for p in foon_files(FOON / folder) if p.suffix == ".txt"]
    assert len(files) == 1 + 1 + 1 + 111 + 111 + 0  # the three universal FOONs, two lab-form sets
    readable = [p for p in files if sql_readable(p.read_bytes())]
    assert readable == files
    con = duckdb.connect()
    create_staging(con)
    handed_back = stage_text_files(
        con, [TextFile(i, p, p.stem) for i, p in enumerate(files)]
    )
    assert {files[i].relative_to(FOON).as_posix() for i in handed_back} == BAD_BLOCK_FILES
    rejected = set()
    for i, path in enumerate(files):
        try:
            read_foon_file(path)
        except InputError:
            rejected.add(i)
    assert rejected == handed_back
    staged_files = con.execute("select count(*) from staged_sources").fetchone()[0]
    assert staged_files == len(files) - 3


@pytest.mark.slow  # the whole corpus, or hundreds of generated files
def test_small_chunks_and_batches_give_the_same_tables(tmp_path, monkeypatch):
    """A large file is parsed in chunks and batches; numbering goes on across them."""
    need_shared()
    from foonkb.loader import text_sql

    monkeypatch.setattr(text_sql, "CHUNK_BYTES", 200)
    monkeypatch.setattr(text_sql, "BATCH_BYTES", 5_000)
    paths = [FOON / "universal" / "FOON.txt", FOON / "foon-111" / "0001-whipped_cream.txt"]  # LF, CRLF
    load(paths, tmp_path / "sql.duckdb")
    assert tables(tmp_path / "sql.duckdb") == reference_tables(paths, tmp_path / "python.duckdb", False)
    con = duckdb.connect()
    create_staging(con)
    assert stage_text_files(con, [TextFile(i, p, p.stem) for i, p in enumerate(paths)]) == set()  # none handed back


@pytest.mark.slow  # the whole corpus, or hundreds of generated files
def test_a_problem_in_a_late_batch_hands_the_whole_file_back(tmp_path, monkeypatch):
    need_shared()
    from foonkb.loader import text_sql

    monkeypatch.setattr(text_sql, "CHUNK_BYTES", 200)
    monkeypatch.setattr(text_sql, "BATCH_BYTES", 5_000)
    path = tmp_path / "late.txt"
    path.write_text((FOON / "universal" / "FOON.txt").read_text() + "//\nO\tbowl\nM\tstir\nM\tpour\nO\tbowl\n")
    handed_back, error, by_sql, _ = read_both_ways(path)
    assert handed_back and error is not None and "second motion" in str(error)
    assert all(not rows for rows in by_sql.values())


@pytest.mark.slow  # the whole corpus, or hundreds of generated files
def test_a_file_handed_back_is_not_parsed_further(tmp_path, monkeypatch):
    """Once a batch finds a problem in a file, its later chunks are skipped (the Python parser reads
    the whole file again), yet counted as progress; the other files are parsed as ever."""
    need_shared()
    from foonkb.loader import text_sql

    monkeypatch.setattr(text_sql, "CHUNK_BYTES", 200)
    monkeypatch.setattr(text_sql, "BATCH_BYTES", 5_000)
    added: list[tuple[int, bool]] = []  # (source id, whether a batch had already handed it back)
    real_add = text_sql._Batches.add

    def add(self, source_id, first_line, content):  # type: ignore[no-untyped-def]
        added.append((source_id, source_id in getattr(self, "handed_back", ())))
        real_add(self, source_id, first_line, content)

    monkeypatch.setattr(text_sql._Batches, "add", add)
    universal = (FOON / "universal" / "FOON.txt").read_text()
    bad = tmp_path / "early.txt"
    bad.write_text("O\tbowl\nM\tstir\nM\tpour\nO\tbowl\n" + universal)
    good = tmp_path / "good.txt"
    good.write_text(universal)
    con = duckdb.connect()
    create_staging(con)
    reported: list[int] = []
    handed_back = stage_text_files(con, [TextFile(0, bad, "early"), TextFile(1, good, "good")], reported.append)
    assert handed_back == {0}
    assert not any(already for _, already in added)
    assert 0 < sum(1 for source_id, _ in added if source_id == 0) < len(universal) // 5_000
    chunked = 0  # what progress counts of a file: its chunks (without the line end at each cut)
    for path in (bad, good):
        with path.open("rb") as handle:
            chunked += sum(len(content) for _, content in text_sql._chunks(handle))
    assert sum(reported) == chunked
    assert con.execute("select count(*) from staged_units").fetchone() == (2376,)


# ---- any text: handed back, or read exactly as the Python parser reads it ---------------------


def staged_rows(con: duckdb.DuckDBPyConnection) -> dict[str, list[tuple]]:
    """The staging tables' rows; an object's identity hashes as normalising takes them: the ones
    its stager computed (the SQL parser), else the ones normalise.sql computes from its lists."""
    identities = (
        "* exclude (identity, check_hash), coalesce(identity, object_identity(label, states, ingredients, container)),"
        " coalesce(check_hash, object_check(label, states, ingredients, container))"
    )
    return {
        t: con.execute(f"select {identities if t == 'staged_objects' else '*'} from {t} order by all").fetchall()
        for t in STAGED
    }


def read_both_ways(path: Path) -> tuple[bool, InputError | None, dict, dict]:
    """Whether the SQL handed the file back, the Python parser's error, and both stagings."""
    by_sql, by_python = duckdb.connect(), duckdb.connect()
    create_staging(by_sql)
    create_staging(by_python)
    handed_back = bool(stage_text_files(by_sql, [TextFile(0, path, path.stem)]))
    try:
        stage_sources(by_python, [(0, read_foon_file(path))])
        error = None
    except InputError as raised:
        error = raised
    return handed_back, error, staged_rows(by_sql), staged_rows(by_python)


def assert_read_alike(path: Path, text: str) -> bool:
    """The property; returns whether the SQL parser read the file itself."""
    path.write_bytes(text.encode("ascii"))
    assert sql_readable(text.encode("ascii"))
    handed_back, error, by_sql, by_python = read_both_ways(path)
    if error is not None:
        assert handed_back, f"the SQL parser accepted a file the Python parser rejects: {error}"
    if handed_back:
        assert all(not rows for rows in by_sql.values()), "a file handed back left rows behind"
        return False
    assert by_sql == by_python
    return True


VALID = {
    "lab form, CRLF, times, flags, urls": (
        "# Source:\thttp://a.example/x\r\n# source: b\r\n//\r\nO278\tmixing bowl\t1\r\nS41\tempty\r\n"
        "O277\tmixer\t0\r\nS79\toff (ready)\r\nM1\tattach\tAssumed\tAssumed\r\nO277\tmixer\t0\r\n"
        "S142\twith\t[mixing bowl]\r\nS0\tattached to\t[mixer]\r\n//\r\n"
    ),
    "simple form, braces, last container wins": (
        "//\nO\tPan\nS\tcontains\t{Egg, oil,,}\nS\tin\t[stove]\nS\ton\t[]\nS\tin\t[ Oven ]\nS\tHot\nS\thot\n"
        "M\tpour *\t<1:10,1:11>\t\nO\tpan\nS\tcontains\t{a}\nS\tcontains\t{}\nS\tunder [cooking pan]\n//\n"
    ),
    "numbered, comments and blank lines inside a block, no final newline": (
        "O1\tknife\n\n#a comment\nS1\tsharp\t\t\nO2\tbread\nM3\tslice*\t\nO4\tbread\nS5\tsliced\n//\n//\n"
        "O1\tcup\t2\nM1\t*pour\nO1\tcup\nS1\tfull"
    ),
    # Each distinct object text is read once: here two texts of one object (its states in another
    # order), each written twice, and one text written on both sides.
    "one object in two texts, each written twice": (
        "O\tpan\nS\thot\nS\tgreasy\nM\theat\nO\tpan\nS\tgreasy\nS\thot\n//\n"
        "O\tpan\nS\tgreasy\nS\thot\nO\tpan\nS\thot\nS\tgreasy\nM\tmix\nO\tbowl\n"
    ),
    "notes: no outputs, bare-tool outputs with quotes": (
        "O\tspoon\nM\tstir\n//\nO\tbowl\nS\tempty\nM\tstack\nO\tit's\nO\tsay \"hi\"\nO\tboth'\"\\\nO\tbowl\n"
    ),
}


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("case", sorted(VALID))
def test_well_formed_text_is_read_by_sql_as_by_python(case, tmp_path):
    assert assert_read_alike(tmp_path / "unit.txt", VALID[case]), "the SQL parser handed a well-formed file back"


INVALID = {
    "S before O": "S\tempty\nO\tbowl\nM\tstir\nO\tbowl\n",
    "S after the motion": "O\tbowl\nM\tstir\nS\tempty\nO\tbowl\n",
    "two motions": "O\tbowl\nM\tstir\nM\tpour\nO\tbowl\n",
    "no motion": "O\tbowl\nS\tempty\n",
    "no inputs": "M\tstir\nO\tbowl\n",
    "unknown tag": "O\tbowl\nX\tstir\nO\tbowl\n",
    "tag without text": "O\tbowl\nM\nO\tbowl\n",
    "empty label": "O\t \nM\tstir\nO\tbowl\n",
    "empty motion": "O\tbowl\nM\t *\nO\tbowl\n",
    "unterminated brace": "O\tbowl\nS\tcontains\t{a,b\nM\tstir\nO\tbowl\n",
    "unterminated bracket in a state": "O\tbowl\nS\ton\ttop [x\nM\tstir\nO\tbowl\n",
    "empty state": "O\tbowl\nS\t \nM\tstir\nO\tbowl\n",
    "no unit at all": "# nothing\n//\n",
    "a word after an object's label": "O\tbowl\tempty\nM\tstir\nO\tbowl\n",
    "a fourth field on an O line": "O1\tbowl\t1\t8\t9\nM\tstir\nO\tbowl\n",
    "a third field on an S line": "O\tbowl\nS\tin\t[pan]\thot\nM\tstir\nO\tbowl\n",
    "a tag after a space": " O\tbowl\nM\tstir\nO\tbowl\n",  # valid, but read by Python only
    # The object text is read once: clean in the first block, its lower-cased tag in the second
    # is still found (the tag is checked on the block's own text).
    "a lower-case tag on an object read clean elsewhere": "O\tbowl\nS\thot\nM\tstir\nO\tpan\n//\nO\tbowl\ns\thot\nM\tstir\nO\tpan\n",
}


@pytest.mark.parametrize("case", sorted(INVALID))
def test_ill_formed_text_is_handed_to_the_python_parser(case, tmp_path):
    path = tmp_path / "unit.txt"
    path.write_text(INVALID[case])
    handed_back, error, by_sql, by_python = read_both_ways(path)
    assert handed_back
    assert all(not rows for rows in by_sql.values())
    assert (error is None) == (case == "a tag after a space")
    if error is None:
        assert by_python["staged_units"]


@pytest.mark.parametrize(
    "data, readable",
    [
        (b"O\tbowl\r\nM\tstir\r\n", True),
        (b"O\tbowl\rM\tstir\n", False),  # a CR that ends no line
        (b"O\tbowl\r\r\n", False),
        (b"O\tbowl\r", False),
        (b"\xef\xbb\xbfO\tbowl\n", False),  # a byte-order mark
        ("O\tcaf\u00e9\n".encode(), False),  # lower-casing beyond ASCII is Python's
        (b"O\tbowl\x0c\n", False),  # a form feed
    ],
)
def test_only_plain_ascii_text_goes_to_the_sql_parser(data, readable):
    assert sql_readable(data) is readable


FRAGMENTS = st.sampled_from(
    [
        "O\tbowl", "O12\tBowl \t1", " O\tbowl", "O \tpan\t0", "O\t", "O\tit's", "O\tx\"y\\", "o\tcup",
        "S\tempty", "S\tcontains\t{a, B,}", "S\tin\t[bowl]", "S\ton\t[]", "S\t{}", "S\ton\t{x",
        "S\tunder [pan]", "S\twith\t[", "S\tx}", "S\t", "S3\tHot", "S\thot", "S\tin\t[ pan ]\t",
        "S\tin\t[a]x", "S\tcontains\t{a}\t{b", "S\tin\t[a]\tb", "S\thot\t \t{x}",
        "O\tonion\tchopped", "O1\tx\t1\t8", "O\tx\t1\t2\t3", "O\tx\t\t7", "O\tx\t1 \t8\t \t", "S\t\t{a}", "S\t \t", "S\tx\t{a}}", "S\t[x]", "S\tcontains\t{a,b",
        "M\tpour*", "M\t*", "M7\tstir\t0:12\t0:15", "M\tcut\t<1:10,1:11>", "M\tmix \t\t", "M",
        "//", "// end", "#x", "# Source:\thttp://x", "", "   ", "\t", "X\tbad",
    ]
)


OBJECT_LINES = st.sampled_from(
    ["O\tbowl", "O12\tBowl \t1", "O\tpan\t0", "O\tit's", "O\tx\"y\\", "O\tcup", "O\tbowl\t1\t", "O\tKnife", "O189\tFudge\t1\t8", "O\tpan\t00\t "]
)
STATE_LINES = st.sampled_from(
    [
        "S\tempty", "S\tcontains\t{a, B,}", "S\tin\t[bowl]", "S\ton\t[]", "S\t{}", "S\tunder [pan]", "S\tx}",
        "S3\tHot", "S\thot", "S\tin\t[ pan ]\t", "S\tcontains\t{}", "S\tempty\t\t", "S\tcut\tin half",
        "S\ton\t[a] \t ", "S\t\t{a}", "S\t[x]", "S\tx\t{a}}", "S\t  cut \t  in [half] ",
    ]
)
MOTION_LINES = st.sampled_from(
    ["M\tpour*", "M7\tstir\t0:12\t0:15", "M\tcut\t<1:10,1:11>", "M\tmix \t\t", "M\t*pour", "M3\tslice *"]
)
OBJECT = st.tuples(OBJECT_LINES, st.lists(STATE_LINES, max_size=3))


@st.composite
def foon_texts(draw) -> str:
    """FOON text built as blocks (inputs, motion, outputs), with comments, blank lines, odd
    separators, CRLF or not, and now and then one line swapped for any fragment (often a bad one)."""
    lines = draw(st.lists(st.sampled_from(["# Source:\thttp://x", "#x"]), max_size=2))
    for index in range(draw(st.integers(1, 4))):
        if index or draw(st.booleans()):
            lines.append(draw(st.sampled_from(["//", "// end", "//"])))
        inputs, outputs = draw(st.lists(OBJECT, min_size=1, max_size=3)), draw(st.lists(OBJECT, max_size=3))
        for label, states in inputs:
            lines += [label, *states]
        lines.append(draw(MOTION_LINES))
        for label, states in outputs:
            lines += [label, *states]
    for _ in range(draw(st.integers(0, 2))):  # comments and blank lines anywhere
        lines.insert(draw(st.integers(0, len(lines))), draw(st.sampled_from(["", "#note"])))
    if draw(st.integers(0, 3)) == 0:
        lines[draw(st.integers(0, len(lines) - 1))] = draw(FRAGMENTS)
    end = draw(st.sampled_from(["\n", "\r\n"]))
    return end.join(lines) + draw(st.sampled_from(["", end]))


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=foon_texts())
def test_any_text_is_handed_back_or_read_exactly(tmp_path, text):
    assert_read_alike(tmp_path / "unit.txt", text)


@pytest.mark.slow  # the whole corpus, or hundreds of generated files
def test_the_generated_texts_are_mostly_read_by_sql(tmp_path):
    """The property above would hold vacuously if the SQL parser handed every text back."""
    read = []

    @settings(max_examples=200, deadline=None, database=None, derandomize=True)
    @given(text=foon_texts())
    def count(text):
        read.append(assert_read_alike(tmp_path / "unit.txt", text))

    count()
    assert sum(read) >= len(read) // 2


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_load_leaves_no_temp_table_on_the_connection(tmp_path):
    """A notebook's connection keeps nothing of a load, whether it stored or failed."""
    from foonkb import connect

    good = tmp_path / "good.txt"
    good.write_text(VALID["simple form, braces, last container wins"])
    bad = tmp_path / "bad.txt"
    bad.write_text(INVALID["two motions"])
    with connect(tmp_path / "kb.duckdb") as kb:
        kb.load(good)
        kb.load(good, append=True)  # staged the stored sources through a temp view
        with pytest.raises(InputError):
            kb.load(bad)
        temp = kb.con.execute("select count(*) from duckdb_tables() where temporary").fetchone()[0]
        assert temp == 0
        views = kb.con.execute("select count(*) from duckdb_views() where temporary and not internal").fetchone()[0]
        assert views == 0
        macros = kb.con.execute(
            "select count(*) from duckdb_functions() where database_name = 'temp' and function_type like '%macro%'"
        ).fetchone()[0]
        assert macros == 0
        assert kb.con.execute("select count(*) from units").fetchone()[0] == 1
        drop_staging(kb.con)  # dropping again is harmless


def test_objects_sharing_an_identity_hash_stop_the_load(tmp_path, monkeypatch):
    """Two distinct objects whose 64-bit identity hashes collide (forced here: every object hashes
    alike) are not merged: the load stops, says so, and writes nothing."""
    from foonkb.loader import stage

    from foonkb import FoonkbError

    real = stage.query_text

    def colliding(name: str) -> str:
        text = real(name)
        if name == "load/staging.sql":
            forced = "object_identity(label, states, ingredients, container) as\n    hash(0);"
            text = text.replace(
                "object_identity(label, states, ingredients, container) as\n"
                "    hash(label, state_set(states), ingredient_bag(ingredients), container);",
                forced,
            )
            assert forced in text
        return text

    monkeypatch.setattr(stage, "query_text", colliding)
    path = tmp_path / "unit.txt"
    path.write_text("O\tbowl\nM\tstir\nO\tbowl\nS\tstirred\n")
    with pytest.raises(FoonkbError, match=r"^1 object\(s\) share a 64-bit identity hash"):
        load([path], tmp_path / "kb.duckdb")
    assert not (tmp_path / "kb.duckdb").exists()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_memory_limit_holds_for_the_load_only(tmp_path, run):
    """--memory-limit caps DuckDB during the load and is put back; a bad size is one line."""
    from foonkb import FoonkbError, connect

    path = tmp_path / "unit.txt"
    path.write_text(VALID["simple form, braces, last container wins"])
    with connect(tmp_path / "kb.duckdb") as kb:
        (before,) = kb.con.execute("select current_setting('memory_limit')").fetchone()
        kb.load(path, memory_limit="700MB")
        assert kb.con.execute("select current_setting('memory_limit')").fetchone() == (before,)
        with pytest.raises(FoonkbError, match="memory limit 'lots'"):
            kb.load(path, memory_limit="lots")
        assert kb.con.execute("select count(*) from units").fetchone() == (1,)
    result = run("load", path, "--db", tmp_path / "cli.duckdb", "--memory-limit", "lots")
    assert result.exit_code == 1
    assert result.output.startswith("foonkb: memory limit 'lots': ") and result.output.count("\n") == 1
    assert not (tmp_path / "cli.duckdb").exists()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_listed_objects_the_foon_lacks_are_kept_as_first_listed(tmp_path):
    """A kitchen item and a goal the FOON lacks, the same object with its states in other orders:
    one new object, numbered after the FOON's, with the kitchen's order (the first listing)."""
    import json

    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "unit.txt").write_text("O\tbowl\nM\tstir\nO\tbowl\nS\tstirred\n")
    bowl = {"label": "cup", "states": ["clean", "dry"], "ingredients": ["b", "a"], "container": None}
    other = {**bowl, "states": ["dry", "clean"], "ingredients": ["a", "b"]}
    (folder / "kitchen.json").write_text(json.dumps([{"label": "bowl", "states": []}, bowl]))
    (folder / "goal_nodes.json").write_text(json.dumps([other, {"label": "bowl", "states": ["stirred"]}]))
    load([folder], tmp_path / "sql.duckdb")
    got = tables(tmp_path / "sql.duckdb")
    assert got == reference_tables([folder], tmp_path / "python.duckdb", False)
    assert [row[2] for row in got["object_states"] if row[0] == 2] == ["clean", "dry"]
    assert [(row[1], row[2]) for row in got["kitchen_items"]] == [(0, True), (2, False)]
    assert [(row[1], row[3]) for row in got["goals"]] == [(2, False), (1, True)]


def test_read_ahead_gives_every_item_in_order_and_raises_the_thread_s_error():
    from foonkb.loader.text_sql import _read_ahead

    assert list(_read_ahead(iter(range(1000)), depth=3)) == list(range(1000))

    def failing():
        yield 1
        raise OSError("disk gone")

    got = []
    with pytest.raises(OSError, match="disk gone"):
        for item in _read_ahead(failing(), depth=2):
            got.append(item)
    assert got == [1]


def test_leaving_the_read_ahead_early_stops_its_thread_and_closes_the_source():
    import threading

    from foonkb.loader.text_sql import _read_ahead

    closed = []

    def endless():
        try:
            n = 0
            while True:
                yield n
                n += 1
        finally:
            closed.append(True)

    for item in _read_ahead(endless(), depth=4):
        if item == 10:
            break
    assert closed == [True]
    assert not [t for t in threading.enumerate() if t.name == "foonkb-read-ahead"]
