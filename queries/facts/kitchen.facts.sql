-- kitchen(o): objects the kitchen has at the start. Items that neither the FOON nor a goal
-- mentions can take part in nothing, and are left out (they stay in kitchen_items).
select distinct k.object_id
from kitchen_items k
where k.in_foon or k.object_id in (select object_id from goals)
