-- One row of datalog_outputs (queries/datalog/outputs.sql), replacing the relation's earlier one:
-- relation, program, rows, engine, seconds.
delete from datalog_outputs where lower(relation) = lower($relation);
insert into datalog_outputs values ($relation, $program, $rows, $engine, $seconds, current_timestamp, false);
