-- unit_input(u, position, o): the inputs of each unit, positions 0..n_inputs-1.
select unit_id, position, object_id from unit_inputs
