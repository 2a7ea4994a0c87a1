-- The dish the FOON itself makes of a reference dish that is an intermediate (adapt --design
-- skeleton, foonkb/adapt/compose.py; issue 44, a cook's round 1): where the reference dish's line
-- has no heat (pancake batter, mixed in a bowl), the FOON's own way on from it. A chain starts at a
-- unit that moves food of $label from another place into a vessel of $vessels (the batter poured
-- into [pan]) and follows that object forward, unit by unit, through the units that take it and
-- give food (no utensil) in the same vessel (flipped: pancake, partly cooked; cooked: pancake,
-- cooked), at most 4 units, until a food in a cooked state of $cooked. compose.py moves the
-- recipe's mixture into that vessel by the first unit and heats it by the others, instead of the
-- FOON's most frequent heating unit of some vessel (a batter baked in a tray).
-- Only chains with a heating motion (motion_class, from rules/cook_term.facts) count; the
-- shortest first, then the lowest unit ids. One row per unit of each chain: chain (its first unit),
-- position (0: the move), unit id, motion, vessel, the food's label and states there.
-- Parameters: $label (varchar), $vessels, $cooked (lists of varchar).
with recursive food_out as (
    select uo.unit_id, o.object_id, o.label, o.container,
           coalesce((select list_sort(list(s.state)) from object_states s where s.object_id = o.object_id), []::varchar[]) as states
    from unit_outputs uo
    join objects o on o.object_id = uo.object_id
    where not o.is_bare_tool and o.label not in (select label from utensils)
      and o.container in (select unnest($vessels::varchar[]))
),
chain(start, position, unit_id, object_id, label, vessel, states, path) as (
    select f.unit_id, 0, f.unit_id, f.object_id, f.label, f.container, f.states, [f.unit_id]
    from food_out f
    join unit_inputs ui on ui.unit_id = f.unit_id
    join objects oi on oi.object_id = ui.object_id
    where f.label = $label and oi.label = $label and oi.container is distinct from f.container
    union all
    select c.start, c.position + 1, f.unit_id, f.object_id, f.label, f.vessel, f.states, list_append(c.path, f.unit_id)
    from chain c
    join unit_inputs ui on ui.object_id = c.object_id
    join (select unit_id, object_id, label, container as vessel, states from food_out) f on f.unit_id = ui.unit_id
    where f.vessel = c.vessel and c.position < 4 and not list_contains(c.path, f.unit_id)
      and len(list_intersect(c.states, $cooked::varchar[])) = 0
),
done as (  -- each chain that reaches a cooked food with a heating motion on the way
    select c.start, c.path
    from chain c
    where len(list_intersect(c.states, $cooked::varchar[])) > 0 and c.position > 0
      and exists (select 1 from units u join motion_class m on m.motion = u.motion
                  where list_contains(c.path, u.unit_id) and m.class = 'heating')
    qualify row_number() over (partition by c.start order by len(c.path), c.path) = 1
),
best as (
    select start, path from done order by len(path), path limit 1
)
select c.start, c.position, c.unit_id, u.motion, c.vessel, c.label, c.states
from chain c
join best b on b.start = c.start and list_contains(b.path, c.unit_id) and c.position < len(b.path)
join units u on u.unit_id = c.unit_id
where c.path = b.path[1:c.position + 1]
order by c.position;
