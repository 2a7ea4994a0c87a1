-- unit_output(u, o): the outputs of each unit.
select unit_id, object_id from unit_outputs
