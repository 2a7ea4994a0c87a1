-- The steps of one answer as a table (foonkb.render.answer.Answer.to_relation and to_arrow): one bound
-- list per column, unnested side by side. Each object of a step is described in one line
-- (`egg (cracked) in [bowl]`); `by` is robot, or human where planned with a human helper;
-- input_ids and output_ids are the same objects' object_id, in the same order (join objects).
-- Parameters: $step, $unit_id, $motion, $depth, $success_rate, $n_inputs, $inputs, $outputs, $by,
-- $input_ids, $output_ids (lists of equal length).
select unnest($step::integer[]) as step,
       unnest($unit_id::integer[]) as unit_id,
       unnest($motion::varchar[]) as motion,
       unnest($depth::bigint[]) as depth,
       unnest($success_rate::double[]) as success_rate,
       unnest($n_inputs::integer[]) as n_inputs,
       unnest($inputs::varchar[][]) as inputs,
       unnest($outputs::varchar[][]) as outputs,
       unnest($by::varchar[]) as "by",
       unnest($input_ids::integer[][]) as input_ids,
       unnest($output_ids::integer[][]) as output_ids
