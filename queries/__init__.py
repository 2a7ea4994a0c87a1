"""Data, not code: the SQL query files, installed as foonkb.queries so the package can find them."""
