-- The blocks a load left out (--skip-bad-blocks), for `foonkb load` to warn of, in order.
select path, line, message from load_warnings where kind = 'skipped block';
