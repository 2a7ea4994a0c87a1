-- unit(u, motion, n_inputs): every distinct functional unit.
select unit_id, motion, n_inputs from units
