"""Time limits: a Datalog program that never ends stops on Ctrl-C or at its limit, and a limit too long
for a timer is refused in one line.

From the hostile rounds of issues 11 and 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import subprocess
import sys
import time

import pytest
from conftest import ENGINES, FOREVER, interrupt_after

# ---- 3. a Datalog program that never ends -----------------------------------------------------------

@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_program_that_never_ends_stops_on_ctrl_c_within_a_second(tmp_path, engine):
    (tmp_path / "forever.dl").write_text(FOREVER)
    status, err, took = interrupt_after(2, "datalog", "forever.dl", "-F", ".", "-D", "out", "--engine", engine, cwd=tmp_path)
    assert (status, err) == (130, "foonkb: interrupted (Ctrl-C); nothing was committed\n")
    assert took < 1
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("one_query", [True, False])
def test_a_program_that_never_ends_stops_at_its_time_limit(tmp_path, one_query):
    from foonkb.datalog import DatalogError, Evaluator, compile_file

    (tmp_path / "forever.dl").write_text(FOREVER)
    evaluator = Evaluator(compile_file(tmp_path / "forever.dl"), recursive_query=one_query, time_limit=0.5)
    started = time.perf_counter()
    with pytest.raises(DatalogError, match="stopped at the time limit of 0.5 s: the program may never terminate"):
        evaluator.run()
    assert time.perf_counter() - started < 3


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_never_ending_recursive_query_stops_at_its_time_limit_every_time(tmp_path):
    """DuckDB 2.0.1, interrupting a recursive query that never ends on two threads, waited for good
    1 run in 16-40 here (the suite hung on it twice); the evaluator runs such queries on one
    thread. Forty runs in a child process, which is killed if one of them hangs."""
    (tmp_path / "forever.dl").write_text(FOREVER)
    script = (
        "import sys\n"
        "from foonkb.datalog import DatalogError, Evaluator, compile_file\n"
        "for _ in range(40):\n"
        "    try:\n"
        "        Evaluator(compile_file(sys.argv[1]), recursive_query=True, time_limit=0.15).run(threads=2)\n"
        "    except DatalogError:\n"
        "        pass\n"
        "    else:\n"
        "        raise SystemExit('a never-ending program ended')\n"
        "print('stopped 40 times')\n"
    )
    try:
        done = subprocess.run(
            [sys.executable, "-c", script, str(tmp_path / "forever.dl")], capture_output=True, text=True, timeout=90
        )
    except subprocess.TimeoutExpired:
        pytest.fail("an evaluation stopped at its time limit hung (DuckDB waiting on a recursive query's tasks)")
    assert (done.returncode, done.stdout) == (0, "stopped 40 times\n"), done.stderr


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("one_query", [True, False])
def test_the_time_limit_holds_when_an_interrupt_is_lost(tmp_path, one_query):
    """DuckDB forgets an interrupt that arrives between two queries; the suite once hung on it (the
    recursive query of a never-ending program began just after the time limit's one interrupt).
    The first interrupt is dropped here: the next one, 50 ms later, stops the evaluation."""
    import threading

    from foonkb.datalog import DatalogError, Evaluator, compile_file

    class FirstInterruptLost:
        def __init__(self, con):
            self._con, self.interrupts = con, 0

        def interrupt(self):
            self.interrupts += 1
            if self.interrupts > 1:
                self._con.interrupt()

        def __getattr__(self, name):
            return getattr(self._con, name)

    (tmp_path / "forever.dl").write_text(FOREVER)
    evaluator = Evaluator(compile_file(tmp_path / "forever.dl"), recursive_query=one_query, time_limit=0.5)
    real = evaluator.con
    evaluator.con = lossy = FirstInterruptLost(real)
    rescue = threading.Timer(10, real.interrupt)  # so that a regression fails the test, not hangs it
    rescue.start()
    started = time.perf_counter()
    try:
        with pytest.raises(DatalogError, match="stopped at the time limit of 0.5 s"):
            evaluator.run()
    finally:
        rescue.cancel()
    # one recursive query: only a second interrupt stops it; the loop also looks between statements
    assert time.perf_counter() - started < 3 and lossy.interrupts >= (2 if one_query else 1)
    calls = lossy.interrupts
    time.sleep(0.2)
    assert lossy.interrupts == calls  # none after run() returned
    assert real.execute("select 42").fetchall() == [(42,)]  # the connection is usable again


@pytest.mark.parametrize("engine", ENGINES)
def test_datalog_and_derive_take_a_time_limit(run, tmp_path, sample_db, engine):
    (tmp_path / "forever.dl").write_text(FOREVER)
    started = time.perf_counter()
    result = run(
        "datalog", tmp_path / "forever.dl", "-F", tmp_path, "-D", tmp_path / "out", "--time-limit", "0.5", "--engine", engine
    )
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert "stopped at the time limit of 0.5 s" in result.output
    assert time.perf_counter() - started < 5
    assert not (tmp_path / "out").exists() and [p.name for p in tmp_path.iterdir()] == ["forever.dl"]
    result = run("derive", "--db", sample_db, "--time-limit", "0", "--engine", engine)
    assert result.output.startswith("foonkb: --time-limit: ")


# ---- 5. time limits -------------------------------------------------------------------------------

@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("value", ["1e99", "9223372037", "1e400"])
def test_a_time_limit_too_long_for_a_timer_is_refused_in_one_line(run, tmp_path, sample_derived_db, engine, value):
    """A timer cannot wait past threading.TIMEOUT_MAX: its thread died and the limit was gone."""
    (tmp_path / "forever.dl").write_text(FOREVER)
    commands = [
        ["datalog", tmp_path / "forever.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", engine],
        ["derive", "--db", sample_derived_db, "--engine", engine],
        ["plan", "tea", "--db", sample_derived_db, "-s", "fewest-units"],
    ]
    for command in commands:
        result = run(*command, "--time-limit", value)
        assert result.exit_code == 1, (command, result.output)
        assert result.output.count("\n") == 1 and result.output.startswith("foonkb: --time-limit: "), result.output
    assert not (tmp_path / "out").exists()


def test_the_api_refuses_a_time_limit_too_long_for_a_timer(sample_derived_db):
    import foonkb
    from foonkb.datalog import DatalogError, Evaluator, parse_program
    from foonkb.datalog.check import check_program

    with foonkb.connect(str(sample_derived_db), read_only=True) as kb:
        with pytest.raises(foonkb.FoonkbError, match="give at most 9223372036 seconds"):
            kb.plan("tea", strategy="fewest-units", time_limit=1e99)
    with pytest.raises(DatalogError, match="give at most"):
        Evaluator(check_program(parse_program(FOREVER, "forever.dl")), time_limit=1e99)
