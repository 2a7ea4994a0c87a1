-- The planner's derived tables that lack a column this foonkb's derive writes: tables an older
-- foonkb derived, before ids had one name across every table (object_id, unit_id,
-- goal_object_id, input_object_id). No rows: every one is as the planner reads it.
--   duckdb foon.duckdb < queries/plan/outdated_derived.sql
with expected(table_name, column_name) as (
    values ('required', 'unit_id'), ('required', 'object_id'), ('produces', 'unit_id'), ('produces', 'object_id'),
           ('reachable', 'object_id'), ('depth', 'object_id'), ('unit_depth', 'unit_id'),
           ('blocked', 'goal_object_id'), ('blocked', 'object_id'), ('choice', 'object_id'), ('choice', 'unit_id'),
           ('required_input', 'unit_id'), ('required_input', 'input_object_id')
)
select distinct e.table_name
from expected e
anti join duckdb_columns() c
    on c.database_name = current_database() and c.schema_name = 'main'
   and c.table_name = e.table_name and c.column_name = e.column_name
order by e.table_name;
