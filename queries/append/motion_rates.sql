-- The motions the motions file rates, with their success rates, for `load --append`.
--   duckdb foon.duckdb < queries/append/motion_rates.sql
select motion, success_rate from motions where success_rate is not null order by motion;
