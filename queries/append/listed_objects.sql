-- The objects the kitchen items, goals and dishes name, with their states and ingredients in
-- written order (after queries/append/stored_objects.sql): `load --append` stages these lists
-- again (loader/store.py, read_back).
select object_id, label, states, ingredients, container
from stored_objects
where object_id in (select object_id from kitchen_items union select object_id from goals union select object_id from dishes)
order by object_id;
