-- Labels that are no food: the utensils, and every label some object is held in (a container).
-- What foonkb.quality leaves out when it looks for food in a tree. No parameters.
select label from utensils
union
select distinct container from objects where container is not null
order by 1;
