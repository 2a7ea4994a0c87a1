-- Reference dishes for a recipe: the dishes of its type (recipe_category.json, loaded into
-- dish_types and dishes), scored by how many of the recipe's ingredients match one of the dish's.
-- The first row is the choice: a dish the kitchen can make (when there is one), then the one the
-- recipe's title names best (setup.sql's title_match: exact, plural, word; then a dish of a
-- category the title ends with, title_kind 'dish type'; a recipe without a title leaves every
-- dish equal here), then the most ingredients matched, then the stronger
-- matches, then the fewest dish ingredients the recipe lacks, then the lowest id. Needs
-- queries/adapt/setup.sql and `foonkb derive` (reachable).
-- Parameters: $recipes (list of {recipe: a number, type, title (or null), ingredients: labels}), $threshold, and
-- $any_type: score the dishes of every category instead (foonkb.adapt.adapt asks, for a recipe none of
-- whose type's dishes the kitchen can make).
-- One row per recipe and dish scored, best first (`rank` 1 is the choice; foonkb.adapt.adapt
-- takes the next where the choice is refused), with how many dishes were scored and how the
-- title names the dish (`title_kind`).
with recipe as (
    select r.recipe, r.type, r.title, r.ingredients
    from (select unnest($recipes::struct(recipe integer, type varchar, title varchar, ingredients varchar[])[]) as r)
), dish as (
    -- The type's dishes, and those of a category the title ends with (setup.sql's
    -- title_names_type: "Chicken stir-fry" names stir_fry's stir-fried rice for a recipe of type rice).
    select recipe.recipe, d.object_id,
           coalesce(any_value(title_match(recipe.title, o.label)),
                    case when bool_or(title_names_type(recipe.title, t.type) and label_text(t.type) <> label_text(recipe.type))
                         then 'dish type' end) as title_kind
    from recipe join dish_types t
        on $any_type or label_text(t.type) = label_text(recipe.type) or title_names_type(recipe.title, t.type)
    join dishes d using (category_id) join objects o using (object_id)
    group by recipe.recipe, d.object_id
), wanted as (
    select recipe, name as ingredient, label_text(name) as text, label_key(name) as key
    from (select distinct recipe, unnest(ingredients) as name from recipe)
), dish_ingredient as (
    select distinct i.object_id, i.ingredient, f.text, f.key
    from (select distinct object_id from dish) d
    join object_ingredients i using (object_id) join label_forms f on f.label = i.ingredient
), pair as (
    -- Each recipe ingredient's strongest match among each dish's ingredients.
    select dish.recipe, dish.object_id, w.ingredient as wanted, di.ingredient as known,
           match_kind(w.text, w.key, di.text, di.key, $threshold) as kind,
           round(jaro_winkler_similarity(w.key, di.key), 3) as score
    from dish join dish_ingredient di using (object_id) join wanted w using (recipe)
    where kind is not null
    qualify row_number() over (
        partition by dish.recipe, dish.object_id, w.ingredient order by match_rank(kind) desc, score desc, di.ingredient
    ) = 1
), scored as (
    select dish.recipe, dish.object_id, any_value(dish.title_kind) as title_kind,
           count(pair.wanted) as matched,
           coalesce(sum(match_rank(pair.kind)), 0) as strength,
           list({'ingredient': pair.wanted, 'dish_ingredient': pair.known, 'kind': pair.kind, 'score': pair.score}
                order by pair.wanted) filter (where pair.wanted is not null) as matches
    from dish left join pair using (recipe, object_id)
    group by dish.recipe, dish.object_id
), size as (
    select object_id, count(*) as n_ingredients from object_ingredients group by object_id
)
select s.recipe,
       s.object_id,
       s.matched,
       coalesce(s.matches, []) as matches,
       r.object_id is not null as reachable,
       coalesce(size.n_ingredients, 0) - s.matched as unlisted,
       count(*) over (partition by s.recipe) as candidates,
       s.title_kind,
       row_number() over (
           partition by s.recipe
           order by reachable desc, match_rank(s.title_kind) desc, s.title_kind is not null desc, s.matched desc,
                    s.strength desc, unlisted, s.object_id
       ) as rank
from scored s left join reachable r on r.object_id = s.object_id left join size on size.object_id = s.object_id
order by s.recipe, rank;
