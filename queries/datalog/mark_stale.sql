-- A load or derive replaced tables a `datalog --db` program may have read: its outputs are stale.
update datalog_outputs set stale = true;
