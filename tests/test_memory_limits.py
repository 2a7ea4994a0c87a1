"""Memory limits: one that is no size is refused in one line; running out of one names the rule, not
the clean-up.

From the hostile round of issue 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import pytest

# ---- 4. memory limits ---------------------------------------------------------------------------------

@pytest.mark.parametrize("value", ["-5GB", "lots", "5 parsecs", ""])
def test_a_memory_limit_that_is_no_size_is_refused_in_one_line(run, sample_derived_db, value):
    result = run("derive", "--db", sample_derived_db, "--memory-limit", value)
    assert result.exit_code == 1 and result.output.endswith(f"foonkb: memory limit {value!r}: give a size such as 3GB or 500MB\n")


@pytest.mark.slow
def test_running_out_of_a_memory_limit_is_one_line_naming_the_rule_not_the_cleanup(run, universal_derived_db, tmp_path):
    import shutil

    db = tmp_path / "kb.duckdb"
    shutil.copy(universal_derived_db, db)
    before = db.read_bytes()
    result = run("derive", "--db", db, "--memory-limit", "20MB", "--engine", "duckdb")
    assert result.exit_code == 1
    error = result.output.splitlines()[-1]
    assert result.output.count("\n") == 2  # "deriving ...", then the error
    assert "reachability.dl:" in error and "Out of Memory Error" in error and "raise --memory-limit" in error
    assert "transaction is aborted" not in error and "SET memory_limit" not in error
    assert db.read_bytes() == before
