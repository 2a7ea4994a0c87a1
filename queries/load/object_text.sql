-- Each object as one readable line, as foonkb prints it: `label (state, ...) containing
-- {ingredient, ...} in [container]`, such as `bread (toasted) containing {butter, sugar} in
-- [cooking pan]`. A view: `select text from object_text where object_id = 841`. Every load makes it;
-- a knowledge base loaded before it existed gets it as a temporary view when foonkb opens it.
-- column object_id: the object (-> objects)
-- column text: the object as one line, as foonkb prints it
create or replace view object_text as
select o.object_id,
       o.label
       || coalesce(' (' || (select string_agg(s.state, ', ' order by s.position)
                            from object_states s where s.object_id = o.object_id) || ')', '')
       || coalesce(' containing {' || (select string_agg(i.ingredient, ', ' order by i.position)
                                       from object_ingredients i where i.object_id = o.object_id) || '}', '')
       || coalesce(' in [' || o.container || ']', '') as text
from objects o;
