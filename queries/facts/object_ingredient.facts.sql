-- object_ingredient(o, position, ingredient): the ingredients of each object (a multiset).
select object_id, position, ingredient from object_ingredients
