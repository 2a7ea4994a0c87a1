"""Data, not code: the Soufflé rules (*.dl), installed as foonkb.rules so the package can find them."""
