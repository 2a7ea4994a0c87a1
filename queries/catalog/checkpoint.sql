-- Write what the write-ahead log holds into the database file (what closing the file does too):
-- foonkb's Python API runs it in a thread of its own after `derive`, so the checkpoint overlaps
-- the planning that follows instead of waiting for close (foonkb/runtime/database.py).
checkpoint;
