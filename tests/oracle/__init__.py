"""The test oracles: the Python loader and normaliser the SQL loader is checked against."""
