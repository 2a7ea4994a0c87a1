-- kitchen(o): objects the kitchen has at the start.
select distinct object_id from kitchen_items order by object_id
